# Smoke tests: the command-line program itself.
add_test(NAME smoke.version COMMAND pdamp_cli --version)
set_tests_properties(smoke.version PROPERTIES LABELS smoke PASS_REGULAR_EXPRESSION "pdamp [0-9]+\\.[0-9]+")
add_test(NAME smoke.help COMMAND pdamp_cli --help)
set_tests_properties(smoke.help PROPERTIES LABELS smoke PASS_REGULAR_EXPRESSION "run.*check.*schema")
add_test(NAME smoke.schema COMMAND pdamp_cli schema)
set_tests_properties(smoke.schema PROPERTIES LABELS smoke PASS_REGULAR_EXPRESSION "damper.particles.diameter")

# Bad input: one clear error line naming file, key and allowed range; non-zero exit; no crash.
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh)
set(bad ${CMAKE_CURRENT_SOURCE_DIR}/bad)
function(bad_input name pattern)
  add_test(NAME smoke.bad_input.${name} COMMAND bash ${expect} "${pattern}" $<TARGET_FILE:pdamp_cli> check ${bad}/${name}.toml)
  set_tests_properties(smoke.bad_input.${name} PROPERTIES LABELS smoke)
endfunction()
bad_input(malformed "malformed.toml:6:[0-9]+: malformed TOML")
bad_input(unknown_key "unknown_key.toml:8: unknown key 'run.seeed'; did you mean 'seed'")
bad_input(retired_settle_cycles "retired_settle_cycles.toml:8: run.settle_cycles: is no longer read; steady state is detected: \\[sweep\\] min_cycles")
bad_input(negative_diameter "damper\\[0\\].particles.diameter: value -0.002 is out of range; allowed: \\(0, 1\\] m")
bad_input(fill_ratio_range "particles.fill_ratio: value 1.5 is out of range; allowed: \\[0, 1\\]")
bad_input(fill_ratio_too_full "damper\\[0\\].particles: 167 spheres fill 0.700 of the cavity .* more than a random packing holds \\(0.64\\); lower fill_ratio or count")
bad_input(zero_density "particles.density: value 0 is out of range; allowed: \\[1, 100000\\] kg/m\\^3")
bad_input(dt_above_limit "run.dt: time step 0.0001 s is unsafe; allowed: <= [0-9.e-]+ s")
bad_input(cylinder_with_size "cavity.size: a cylinder cavity takes diameter and length")
add_test(NAME smoke.bad_input.missing_file COMMAND bash ${expect} "no_such.toml: cannot open case file"
         $<TARGET_FILE:pdamp_cli> run ${bad}/no_such.toml)
set_tests_properties(smoke.bad_input.missing_file PROPERTIES LABELS smoke)

# Every example runs, shortened (few cycles, few frequencies), and writes its results.
# Examples in a folder of their own (examples/blade_mesh/) are named folder_case.
file(GLOB examples CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/examples/*.toml ${CMAKE_SOURCE_DIR}/examples/*/*.toml)
foreach(example ${examples})
  get_filename_component(name ${example} NAME_WE)
  get_filename_component(folder ${example} DIRECTORY)
  if(NOT folder STREQUAL "${CMAKE_SOURCE_DIR}/examples")
    get_filename_component(folder ${folder} NAME)
    set(name ${folder}_${name})
  endif()
  add_test(NAME smoke.example.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_example_short.sh $<TARGET_FILE:pdamp_cli> ${example}
                   ${CMAKE_CURRENT_BINARY_DIR}/examples/${name})
  set_tests_properties(smoke.example.${name} PROPERTIES LABELS smoke TIMEOUT 300)
endforeach()

# The seed study's script (examples/seed_study/run_all.sh): its three runs shortened to one
# frequency and a few cycles, the claims table, and the figures where matplotlib is installed.
add_test(NAME smoke.example.seed_study_script
         COMMAND bash -c "set -e; rm -rf $0; SEED_STUDY_QUIET=1 PDAMP=$1 bash $2 $0 --set 'sweep.frequencies=[134.0]' \
           --set sweep.min_cycles=2 --set sweep.block_cycles=2 --set sweep.max_cycles=6; \
           grep -q 'Denser particles damp better' $0/claims.md; \
           if /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then \
             for f in validation_frf fill_frf density_peak; do test -s $0/figures/$f.png; test -s $0/figures/$f.svg; done; fi"
         ${CMAKE_CURRENT_BINARY_DIR}/examples/seed_study_script $<TARGET_FILE:pdamp_cli>
         ${CMAKE_SOURCE_DIR}/examples/seed_study/run_all.sh)
set_tests_properties(smoke.example.seed_study_script PROPERTIES LABELS smoke TIMEOUT 300)

# Bad input of a coupled case: misplaced cavity, attachment or response point, no frequencies.
bad_input(cavity_off_structure "cavity_off_structure.toml:6: damper\\[0\\].cavity.center: the box does not sit on the structure: 22.5 mm between it and the surface")
bad_input(cavity_over_edge "cavity_over_edge.toml:6: damper\\[0\\].cavity.center: the box's footprint leaves the structure by 8.0 mm beyond its edge at \\(0.182, 0, 0\\) m \\(50 % of its area over nothing")
bad_input(bore_too_big "bore_too_big.toml:6: damper\\[0\\].cavity.center: the bored cylinder does not fit in the material: it breaks out by 3 mm .* misses by 3.5 mm")
bad_input(attachment_off_structure "attachment_off_structure.toml:7: damper\\[0\\].attachment.point: the attachment point .* is off the structure")
bad_input(sweep_without_frequencies "sweep.frequencies: give either `frequencies` or `start`, `stop` and `count` \\(a sweep with no frequencies\\)")
bad_input(sweep_empty_list "sweep.frequencies: expected a number or a non-empty list")
bad_input(response_off_structure "response\\[0\\].point: the response point .* is off the structure")
bad_input(motion_on_fe_structure "structure.motion: is read only when kind = \"prescribed\"")

# Output on request: ParaView files (particles, walls, PVD collection) and time histories.
add_test(NAME smoke.outputs_on_request
         COMMAND bash -c "set -e; out=$0/outputs; rm -rf $out; \
           $1 run $2 --quiet --no-plot --output $out --set sweep.min_cycles=1 --set sweep.block_cycles=2 --set sweep.max_cycles=5 \
             --set 'structure.motion.frequency=[100.0]' --set output.vtk_every=500 --set output.time_history=true; \
           test -s $out/history_0.csv; test -s $out/vtk/point_0/bed.pvd; \
           ls $out/vtk/point_0/particles_0_*.vtp >/dev/null; ls $out/vtk/point_0/walls_0_*.vtp >/dev/null; \
           grep -q 'timestep=' $out/vtk/point_0/bed.pvd; head -1 $out/history_0.csv | grep -q '^time_s,displacement_m'"
         ${CMAKE_CURRENT_BINARY_DIR} $<TARGET_FILE:pdamp_cli> ${CMAKE_SOURCE_DIR}/examples/isolated_damper.toml)
set_tests_properties(smoke.outputs_on_request PROPERTIES LABELS smoke)

# The plots of a study (PNG and SVG; skipped where /usr/bin/python3 has no matplotlib).
add_test(NAME smoke.plots COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plots.sh $<TARGET_FILE:pdamp_cli>
                                  ${CMAKE_CURRENT_BINARY_DIR}/plots)
set_tests_properties(smoke.plots PROPERTIES LABELS smoke TIMEOUT 300 SKIP_RETURN_CODE 77)

# `pdamp check` says how many fill seeds and runs `run` will do.
add_test(NAME smoke.check_fill_seeds
         COMMAND pdamp_cli check ${CMAKE_SOURCE_DIR}/examples/isolated_damper.toml --set run.fill_seeds=3)
set_tests_properties(smoke.check_fill_seeds PROPERTIES LABELS smoke
                     PASS_REGULAR_EXPRESSION "4 drive points x 3 fill seed\\(s\\) \\(1, 2, 3\\) = 12 runs")
add_test(NAME smoke.check_fill_seeds_coupled
         COMMAND pdamp_cli check ${CMAKE_SOURCE_DIR}/examples/quickstart.toml --set run.fill_seeds=2)
set_tests_properties(smoke.check_fill_seeds_coupled PROPERTIES LABELS smoke
                     PASS_REGULAR_EXPRESSION "3 case\\(s\\) x 2 fill seed\\(s\\) \\(1, 2\\) = 6 runs")

# Bad input of a mesh structure: the file, its sections, its node sets.
bad_input(mesh_missing_file "mesh_missing_file.toml:3: structure.mesh.file: .*no_such.msh: cannot open the Gmsh mesh file")
bad_input(mesh_no_thickness "strip.msh: surface 1 \\(physical group skin\\) has shell elements but no thickness")
bad_input(mesh_unknown_node_set "mesh_unknown_node_set.toml:22: response\\[0\\].node_set: no node set 'tpi'; allowed: all \\| physical1d7 \\| root \\| skin \\| stiffener \\| tip")
# Hardened input paths (each once an internal error, a silent zero or a wrong message).
bad_input(overlapping_dampers "overlapping_dampers.toml:9: damper\\[1\\].cavity.center: the cavity of damper\\[1\\] overlaps that of damper\\[0\\]")
bad_input(drive_too_fast "structure.motion.frequency: 50000 Hz gives [0-9.]+ steps per cycle .*allowed: at least 20 steps per cycle")
bad_input(structure_density_near_zero "structure.material.density: value 1e-10 is out of range; allowed: \\[1, 100000\\] kg/m\\^3")
bad_input(long_control_key "long_control_key.toml:5: unknown key 'structure.bad\\\\n\\\\x1b\\[2Jkkk")
function(bad_set name pattern setting)
  add_test(NAME smoke.bad_input.${name} COMMAND bash ${expect} "${pattern}" $<TARGET_FILE:pdamp_cli> check
           ${CMAKE_SOURCE_DIR}/examples/isolated_damper.toml --set "${setting}")
  set_tests_properties(smoke.bad_input.${name} PROPERTIES LABELS smoke)
endfunction()
bad_set(set_index_not_a_number "--set 'damper\\[x\\].particles.count=3': the index in \\[...\\] must be a whole number" "damper[x].particles.count=3")
bad_set(cavity_centre_huge "damper\\[0\\].cavity.center: value 1e\\+300 is out of range; allowed: \\[-10000, 10000\\] m" "damper[0].cavity.center=[1e300, 0, 0]")
bad_set(density_denormal "damper\\[0\\].particles.density: value 5e-324 is out of range; allowed: \\[1, 100000\\]" "damper[0].particles.density=5e-324")
bad_set(seed_above_range "run.seed: value 9000000000000000001 is out of range; allowed: \\[0, 9e\\+18\\]" "run.seed=9000000000000000001")
# Error lines are at most 300 bytes, whatever is echoed.
add_test(NAME smoke.error_line_bounded
         COMMAND bash -c "line=$($0 check $1 2>&1 >/dev/null); test $? -ne 0 && test \${#line} -le 300 && test \${#line} -ge 200"
         $<TARGET_FILE:pdamp_cli> ${bad}/long_control_key.toml)
set_tests_properties(smoke.error_line_bounded PROPERTIES LABELS smoke)
# A response point on the clamp (zero response everywhere): check hung in the peak search.
add_test(NAME smoke.check_response_on_clamp
         COMMAND pdamp_cli check ${CMAKE_SOURCE_DIR}/examples/blade_study.toml --set "response[0].point=[1e-300, 0.0, 0.0]")
set_tests_properties(smoke.check_response_on_clamp PROPERTIES LABELS smoke TIMEOUT 60 PASS_REGULAR_EXPRESSION "valid")
# Long studies: resume after SIGKILL at random moments, stop on SIGINT/SIGTERM, one case per
# folder, shards and merge, MPI ranks; every one compares the tables byte for byte with an
# uninterrupted run of the same small study (resume/sdof_study.toml, about 2 s).
set(resume ${CMAKE_CURRENT_SOURCE_DIR}/resume)
foreach(script resume_after_kill stop_on_signal folder_guard shards_and_merge)
  add_test(NAME smoke.${script} COMMAND bash ${resume}/${script}.sh $<TARGET_FILE:pdamp_cli>
                                        ${CMAKE_CURRENT_BINARY_DIR}/${script})
  set_tests_properties(smoke.${script} PROPERTIES LABELS smoke TIMEOUT 300 RUN_SERIAL TRUE)
endforeach()
add_test(NAME smoke.resume_after_kill_continuation
         COMMAND bash ${resume}/resume_after_kill.sh $<TARGET_FILE:pdamp_cli>
                 ${CMAKE_CURRENT_BINARY_DIR}/resume_after_kill_up up)
set_tests_properties(smoke.resume_after_kill_continuation PROPERTIES LABELS smoke TIMEOUT 300 RUN_SERIAL TRUE)
# The same with checkpoints every 2 cycles: points in progress continue from their newest
# checkpoint (a continuation branch from its last finished frequency's state), a damaged
# checkpoint is refused.
foreach(mode independent up)
  add_test(NAME smoke.resume_after_kill_checkpoints_${mode}
           COMMAND bash ${resume}/resume_after_kill.sh $<TARGET_FILE:pdamp_cli>
                   ${CMAKE_CURRENT_BINARY_DIR}/resume_after_kill_checkpoints_${mode} ${mode} 3 2)
  set_tests_properties(smoke.resume_after_kill_checkpoints_${mode} PROPERTIES LABELS smoke TIMEOUT 300 RUN_SERIAL TRUE)
endforeach()
if(TARGET MPI::MPI_CXX)
  add_test(NAME smoke.mpi_run COMMAND bash ${resume}/mpi_run.sh $<TARGET_FILE:pdamp_cli>
                                      ${CMAKE_CURRENT_BINARY_DIR}/mpi_run)
  set_tests_properties(smoke.mpi_run PROPERTIES LABELS smoke TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
else()
  add_test(NAME smoke.mpi_run COMMAND bash -c "echo 'SKIP: pdamp built without MPI'; exit 77")
  set_tests_properties(smoke.mpi_run PROPERTIES LABELS smoke SKIP_RETURN_CODE 77)
endif()
