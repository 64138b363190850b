#pragma once

#include <string>

namespace slamsim::harness {

// A run's outputs are written into a staging folder beside the output folder and moved into
// place only when the run succeeded, so a failed or interrupted run leaves no partial output
// (a killed run's staging folder is removed by the next run into the same folder).
// An existing output folder is refused (config::ConfigError, before any work) unless
// `replace_existing` (the CLI's --force), which replaces it whole on commit.
class OutputStaging {
 public:
  explicit OutputStaging(std::string out_dir, bool replace_existing = false);
  ~OutputStaging();
  OutputStaging(const OutputStaging&) = delete;
  OutputStaging& operator=(const OutputStaging&) = delete;

  const std::string& path() const { return staging_; }
  // Moves the staged folder into place as the output folder.
  void commit();

 private:
  std::string out_dir_;
  bool replace_existing_ = false;
  std::string staging_;
  bool committed_ = false;
};

}  // namespace slamsim::harness
