#pragma once

#include <string>

namespace slamsim::harness {

// A run's outputs are written into a staging folder beside the output folder and moved into
// place only when the run succeeded, so a failed or interrupted run leaves no partial output.
class OutputStaging {
 public:
  explicit OutputStaging(std::string out_dir);
  ~OutputStaging();
  OutputStaging(const OutputStaging&) = delete;
  OutputStaging& operator=(const OutputStaging&) = delete;

  const std::string& path() const { return staging_; }
  // Moves the staged files into the output folder (creating it; an existing folder keeps its
  // other files, each output replaces its old file).
  void commit();

 private:
  std::string out_dir_;
  std::string staging_;
  bool committed_ = false;
};

}  // namespace slamsim::harness
