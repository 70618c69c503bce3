// Writing a run's output files so that a reader never sees a partial file and the files of one
// folder always come from the same run (SPEC "Invalid input"). An OutputFolder is prepared
// before the work that produces its files, so that a folder that cannot be written is refused
// before minutes of planning, and committed when every file is complete:
// - each file goes to a temporary name in the folder itself (the same file system, so that its
//   rename is atomic), random and created with O_CREAT | O_EXCL | O_NOFOLLOW relative to the
//   folder opened once: a planted file or symlink is neither overwritten nor followed;
// - every file is written and flushed to disk (fsync, where a full disk shows) before any is
//   renamed, so a failure leaves the folder as it was;
// - the renames, and the removal of the products this run does not write (an earlier run's
//   wheels.csv), happen under an exclusive lock on the folder (flock), so that runs into one
//   folder leave the complete set of one of them;
// - the temporary files are removed on every failure and when the folder is not committed;
// - a product never replaces one of the run's input files (a mission saved as DIR/report.json).
// Failures of the machine (permission, read-only or full file system) throw EnvironmentError;
// a path of the wrong kind (a file where the folder goes, a folder where a product goes) and a
// product that is an input throw InputError.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace rnsplan {

class OutputFolder {
 public:
  // Creates `dir` and its parents when missing and checks that files can be created in it (a
  // probe file, removed at once). `products`: the file names a run may leave in dir, each
  // written by this run or removed at commit; `inputs`: the files the run reads.
  OutputFolder(const std::string& dir, std::vector<std::string> products, const std::vector<std::string>& inputs);
  ~OutputFolder();  // removes the temporary files of an uncommitted folder
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Writes `text` to a new temporary file for product `name` (one of the products).
  void write(const std::string& name, const std::string& text);
  // Under the folder's lock: renames every written file to its product name and removes the
  // products not written.
  void commit();

 private:
  // No product is one of the inputs or a folder, and a file can be created: or throws.
  void checkProducts(const std::vector<std::string>& inputs) const;

  std::string dir_;
  int fd_ = -1;  // the folder, opened once; every file is created relative to it
  std::vector<std::string> products_;
  std::vector<std::pair<std::string, std::string>> written_;  // product name, temporary name
};

// One file written the same way, prepared (its folder created when missing and checked) before
// its text is computed: regress --junit and --bench-json.
class OutputFile {
 public:
  explicit OutputFile(const std::string& path);  // InputError when path names a folder
  void commit(const std::string& text);

 private:
  std::string name_;
  OutputFolder folder_;
};

}  // namespace rnsplan
