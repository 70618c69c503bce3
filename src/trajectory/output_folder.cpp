// OutputFolder and OutputFile: temporary files relative to one open folder descriptor, fsync
// before rename, flock around the renames.
#include "trajectory/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "model/errors.hpp"

namespace rnsplan {
namespace {

namespace fs = std::filesystem;

std::string errnoText(int error) { return std::strerror(error); }

// 16 random characters from [a-z0-9]: 82 bits, not guessable from the pid or the time.
std::string randomSuffix() {
  static const char kAlphabet[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  unsigned char bytes[16];
  for (std::size_t got = 0; got < sizeof bytes;) {
    const ::ssize_t n = ::getrandom(bytes + got, sizeof bytes - got, 0);
    if (n < 0 && errno != EINTR) {
      const int error = errno;
      throw EnvironmentError("getrandom", errnoText(error));
    }
    if (n > 0) got += static_cast<std::size_t>(n);
  }
  std::string s;
  for (const unsigned char b : bytes) s += kAlphabet[b % (sizeof kAlphabet - 1)];
  return s;
}

// A new file ".NAME.<random>" in the folder `dir_fd` (O_EXCL: never an existing file or symlink);
// returns its descriptor and sets `temporary` to its name.
int createTemporary(int dir_fd, const std::string& name, std::string& temporary) {
  for (;;) {
    temporary = "." + name + "." + randomSuffix();
    const int fd = ::openat(dir_fd, temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
}

bool sameFile(const struct stat& a, const struct stat& b) { return a.st_dev == b.st_dev && a.st_ino == b.st_ino; }

// The last component of an OutputFile's path, which must name a file.
std::string fileName(const std::string& path) {
  const std::string name = fs::path(path).filename().string();
  if (name.empty() || name == "." || name == "..") throw InputError(path, "", "names a folder; expected a file name");
  return name;
}

}  // namespace

OutputFolder::OutputFolder(const std::string& dir, std::vector<std::string> products,
                           const std::vector<std::string>& inputs)
    : dir_(dir.empty() ? "." : dir), products_(std::move(products)) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec == std::errc::not_a_directory || ec == std::errc::file_exists)
    throw InputError(dir_, "", "cannot create the output folder: a file is in the way (" + ec.message() +
                                   "); name a folder");
  if (ec) throw EnvironmentError(dir_, "cannot create the output folder: " + ec.message());
  fd_ = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) {
    const int error = errno;
    if (error == ENOTDIR) throw InputError(dir_, "", "is a file, not a folder; the outputs go into a folder");
    throw EnvironmentError(dir_, "cannot open the output folder: " + errnoText(error));
  }
  try {
    checkProducts(inputs);
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

void OutputFolder::checkProducts(const std::vector<std::string>& inputs) const {
  std::vector<std::pair<struct stat, std::string>> input_files;
  for (const std::string& input : inputs) {
    struct stat st {};
    if (::stat(input.c_str(), &st) == 0) input_files.emplace_back(st, input);
  }
  for (const std::string& name : products_) {
    struct stat st {};
    if (::fstatat(fd_, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) continue;
    const std::string path = (fs::path(dir_) / name).string();
    if (S_ISDIR(st.st_mode))
      throw InputError(path, "", "is a folder, but rnsplan writes a file of that name: remove it or choose "
                                     "another output folder");
    for (const auto& [input_st, input] : input_files)
      if (sameFile(st, input_st))
        throw InputError(path, "", "is an input of this run (" + input + "); writing the output " + name +
                                       " would replace it: choose another output folder");
  }
  // Creating a file is the only reliable test (root ignores permissions; /proc refuses anyway).
  std::string probe;
  const int fd = createTemporary(fd_, "probe", probe);
  if (fd < 0) {
    const int error = errno;
    throw EnvironmentError(dir_, "cannot create files in the output folder: " + errnoText(error));
  }
  ::close(fd);
  ::unlinkat(fd_, probe.c_str(), 0);
}

OutputFolder::~OutputFolder() {
  for (const auto& [name, temporary] : written_) ::unlinkat(fd_, temporary.c_str(), 0);
  ::close(fd_);
}

void OutputFolder::write(const std::string& name, const std::string& text) {
  if (std::find(products_.begin(), products_.end(), name) == products_.end())
    throw std::logic_error("OutputFolder::write: " + name + " is not one of the folder's products");
  const std::string path = (fs::path(dir_) / name).string();
  std::string temporary;
  const int fd = createTemporary(fd_, name, temporary);
  if (fd < 0) {
    const int error = errno;
    throw EnvironmentError(path, "cannot create a temporary file beside it: " + errnoText(error));
  }
  written_.emplace_back(name, temporary);  // removed by the destructor unless committed
  int error = 0;
  for (std::size_t done = 0; done < text.size() && error == 0;) {
    const ::ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n > 0) done += static_cast<std::size_t>(n);
    else if (n < 0 && errno != EINTR) error = errno;
  }
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) throw EnvironmentError(path, "cannot write: " + errnoText(error));
}

void OutputFolder::commit() {
  while (::flock(fd_, LOCK_EX) != 0) {
    const int error = errno;
    if (error != EINTR) throw EnvironmentError(dir_, "cannot lock the output folder: " + errnoText(error));
  }
  for (const std::string& name : products_) {
    const auto it = std::find_if(written_.begin(), written_.end(), [&](const auto& w) { return w.first == name; });
    const std::string path = (fs::path(dir_) / name).string();
    if (it == written_.end()) {
      if (::unlinkat(fd_, name.c_str(), 0) != 0 && errno != ENOENT) {
        const int error = errno;
        throw EnvironmentError(path, "cannot remove the previous run's file: " + errnoText(error));
      }
    } else {
      if (::renameat(fd_, it->second.c_str(), fd_, name.c_str()) != 0) {
        const int error = errno;
        throw EnvironmentError(path, "cannot rename " + it->second + " to it: " + errnoText(error));
      }
      written_.erase(it);
    }
  }
  ::fsync(fd_);  // the renames themselves on disk
  ::flock(fd_, LOCK_UN);
}

OutputFile::OutputFile(const std::string& path)
    : name_(fileName(path)), folder_(fs::path(path).parent_path().string(), {name_}, {}) {}

void OutputFile::commit(const std::string& text) {
  folder_.write(name_, text);
  folder_.commit();
}

}  // namespace rnsplan
