// Error types shared by every layer. InputError is bad user input (exit code 2 at the CLI):
// its message is one line "file: place: what is wrong (what would be right)". EnvironmentError
// is the machine refusing what valid input needs (exit code 4): a full disk, a permission, a
// read-only or non-writable folder, a closed or full stdout; its message names the path.
#pragma once

#include <stdexcept>
#include <string>

namespace rnsplan {

class InputError : public std::runtime_error {
 public:
  // file: the offending file as the user named it; place: a JSON pointer, an XML element
  // such as "link \"arm_l1\"", or empty; what: the problem and, where possible, the fix.
  InputError(const std::string& file, const std::string& place, const std::string& what)
      : std::runtime_error(compose(file, place, what)) {}

 private:
  static std::string compose(const std::string& file, const std::string& place,
                             const std::string& what) {
    std::string m = file;
    if (!place.empty()) m += (m.empty() ? "" : ": ") + place;
    return m + (m.empty() ? "" : ": ") + what;
  }
};

class EnvironmentError : public std::runtime_error {
 public:
  // path: the file or folder as the user named it (or "stdout"); what: the failure, e.g.
  // "cannot write: No space left on device".
  EnvironmentError(const std::string& path, const std::string& what) : std::runtime_error(path + ": " + what) {}
};

}  // namespace rnsplan
