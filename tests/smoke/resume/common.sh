# Shared by the resume, shard and MPI tests: the tables a study writes, and their comparison.
tables=(frf.csv energy.csv cases.csv runs.csv baseline.csv)
# same_tables REFERENCE_FOLDER FOLDER: every table byte for byte, and summary.json but for its
# wall-clock line.
same_tables() {
  local t
  for t in "${tables[@]}"; do
    cmp "$1/$t" "$2/$t" || { echo "FAIL: $2/$t differs from $1/$t"; return 1; }
  done
  cmp <(grep -v wall_time_s "$1/summary.json") <(grep -v wall_time_s "$2/summary.json") \
    || { echo "FAIL: $2/summary.json differs from $1/summary.json"; return 1; }
}
