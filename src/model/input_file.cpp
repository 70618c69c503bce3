// readInputFile: open without blocking, check the opened file (not the path, which may change
// between a check and the open), read at most the cap.
#include "model/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "model/errors.hpp"

namespace rnsplan {
namespace {

// Closes the descriptor on every exit path.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

std::string mib(std::uintmax_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

[[noreturn]] void fail(const std::string& path, const std::string& why) { throw InputError(path, "", why); }

}  // namespace

std::string readInputFile(const std::string& path, const std::string& what) {
  // O_NONBLOCK: opening a FIFO without a writer returns at once instead of waiting for one; it
  // has no effect on the regular files that are read below.
  const FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (fd.get() < 0) {
    const int error = errno;
    if (error == ENOENT || error == ENOTDIR) fail(path, "cannot read the " + what + ": no such file (check the path)");
    if (error == ELOOP) fail(path, "cannot read the " + what + ": a loop of symbolic links (check the path)");
    throw EnvironmentError(path, "cannot read the " + what + ": " + std::strerror(error));
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) throw EnvironmentError(path, "cannot read the " + what + ": " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) fail(path, "is a folder; expected a " + what);
  if (!S_ISREG(st.st_mode))
    fail(path, "not a regular file (a device, FIFO or socket); expected a " + what);
  const auto size = static_cast<std::uintmax_t>(st.st_size);
  if (size > kMaxInputFileBytes)
    fail(path, "the " + what + " has " + std::to_string(size) + " bytes; rnsplan reads input files of at most " +
                   mib(kMaxInputFileBytes));
  // Read to the end, but never past the cap: the file may grow while it is read.
  std::string text;
  text.reserve(static_cast<std::size_t>(size));
  char buffer[1 << 16];
  for (;;) {
    const ::ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw EnvironmentError(path, "cannot read the " + what + ": " + std::strerror(errno));
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > kMaxInputFileBytes)
      fail(path, "the " + what + " grew beyond " + mib(kMaxInputFileBytes) + " while it was read");
  }
  return text;
}

std::string lineColumn(const std::string& text, std::size_t byte) {
  const std::size_t at = std::min(byte == 0 ? 0 : byte - 1, text.size());
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + at, '\n'));
  const std::size_t line_start = at == 0 ? 0 : text.rfind('\n', at - 1);
  const std::size_t column = line_start == std::string::npos || at == 0 ? at + 1 : at - line_start;
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

void checkXmlNesting(const std::string& xml, const std::string& source) {
  const auto skipPast = [&](std::size_t from, const char* end) {
    const std::size_t at = xml.find(end, from);
    return at == std::string::npos ? xml.size() : at + std::strlen(end);
  };
  int depth = 0;
  for (std::size_t i = xml.find('<'); i < xml.size(); i = xml.find('<', i)) {
    if (xml.compare(i, 4, "<!--") == 0) {
      i = skipPast(i + 4, "-->");
    } else if (xml.compare(i, 9, "<![CDATA[") == 0) {
      i = skipPast(i + 9, "]]>");
    } else if (xml.compare(i, 2, "<?") == 0 || xml.compare(i, 2, "<!") == 0) {
      i = skipPast(i + 2, ">");
    } else if (xml.compare(i, 2, "</") == 0) {
      --depth;  // unbalanced tags are the parser's to report
      i = skipPast(i + 2, ">");
    } else {
      const std::size_t start = i;
      char quote = 0;
      for (++i; i < xml.size() && (quote || xml[i] != '>'); ++i)
        if (quote ? xml[i] == quote : xml[i] == '"' || xml[i] == '\'') quote = quote ? 0 : xml[i];
      if (i < xml.size() && xml[i - 1] != '/' && ++depth > kMaxXmlDepth)
        throw InputError(source, lineColumn(xml, start + 1),
                         "elements nested deeper than " + std::to_string(kMaxXmlDepth) + " levels (a URDF needs 5, an SRDF 3)");
    }
  }
}

}  // namespace rnsplan
