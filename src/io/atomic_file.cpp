#include "seamster/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace seamster {

namespace {

std::string systemError(const std::string& what, const std::filesystem::path& p) {
  return what + " '" + p.string() + "': " + std::strerror(errno);
}

bool writeAll(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

std::string writeFileAtomically(const std::filesystem::path& path, const std::string& bytes,
                                const AtomicWriteOptions& options) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::string tmpl = (dir / ("." + path.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) return systemError("cannot create a temporary file in", dir);
  const std::filesystem::path tmp = tmpl;
  const auto fail = [&](const std::string& message) {
    ::unlink(tmp.c_str());
    return message;
  };
  if (!writeAll(fd, bytes) || ::fsync(fd) != 0) {
    const std::string message = systemError("cannot write", tmp);
    ::close(fd);
    return fail(message);
  }
  ::fchmod(fd, 0644);
  if (::close(fd) != 0) return fail(systemError("cannot close", tmp));

  std::error_code ec;
  if (options.keepBackup && std::filesystem::exists(path, ec)) {
    std::filesystem::path bak = path;
    bak += ".bak";
    std::filesystem::copy_file(path, bak, std::filesystem::copy_options::overwrite_existing, ec);
    if (ec) return fail("cannot keep a backup '" + bak.string() + "': " + ec.message());
  }
  const int renamed = options.rename ? options.rename(tmp, path) : ::rename(tmp.c_str(), path.c_str());
  if (renamed != 0) return fail(systemError("cannot replace", path));
  // Make the rename itself durable.
  const int dirfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dirfd >= 0) {
    ::fsync(dirfd);
    ::close(dirfd);
  }
  return {};
}

bool readFile(const std::filesystem::path& path, std::string& bytes, std::string& error) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    error = "file does not exist";
    return false;
  }
  if (std::filesystem::is_directory(path, ec)) {
    error = "is a directory, not a file";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = std::string("cannot open: ") + std::strerror(errno);
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  bytes = ss.str();
  return true;
}

}  // namespace seamster
