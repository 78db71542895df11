#pragma once
// MPI for `pdamp run` under mpirun (or srun): initialised only when the program was started by
// an MPI launcher (its environment says so), finalised on exit. A build without MPI refuses to
// run as several ranks (each would run the whole study) and says what to do instead.
namespace pdamp::cli {

class MpiSession {
 public:
  MpiSession();  // throws pdamp::Error for several ranks without MPI
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;
};

}  // namespace pdamp::cli
