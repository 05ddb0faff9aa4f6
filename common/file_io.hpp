// SPDX-License-Identifier: BSD-3-Clause
// The project's two ways of writing a file (docs/reliability.md, "File-system faults"), shared by
// the library's table writer, the DEM, the sweep, the command line and the demo. Header-only and
// internal (not installed). Every failure throws Error with a message that starts with the file's
// name and says what failed (create, write, flush, rename, append) and why (strerror).
//  - write_file_atomic: the whole content or nothing. A temporary file in the same folder is
//    written, fsync'ed and renamed over the target, and the folder is fsync'ed; on any failure
//    the temporary is removed and the target is left as it was.
//  - append_to_file: one record at the end of a log-like file (the DEM's g(t) trace). A record
//    that cannot be written whole is cut off again, so the file never ends in half a line.
#ifndef GRAINPACK_COMMON_FILE_IO_HPP
#define GRAINPACK_COMMON_FILE_IO_HPP

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>

namespace grainpack::fileio {

namespace detail {

// Writes all of `content` to fd; returns 0 or the errno of the failure.
inline int write_all(int fd, std::string_view content) {
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t w = ::write(fd, content.data() + done, content.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (w == 0) return EIO;  // a write of nothing would loop for ever
    done += static_cast<std::size_t>(w);
  }
  return 0;
}

inline std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace detail

template <class Error>
void write_file_atomic(const std::string& path, std::string_view content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  auto fail = [&](const char* what, int err) {
    ::unlink(tmp.c_str());
    throw Error(path + ": cannot write: " + what + " failed: " + std::strerror(err) + " (nothing written; the file is as it was)");
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    const int err = errno;
    throw Error(path + ": cannot write: creating " + tmp + " failed: " + std::strerror(err) + " (nothing written)");
  }
  if (const int err = detail::write_all(fd, content)) {
    ::close(fd);
    fail("write", err);
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    fail("fsync", err);
  }
  if (::close(fd) != 0) fail("close", errno);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("rename", errno);
  // The rename is durable once the folder is on disk (a folder that cannot be fsync'ed, on
  // some file systems, is no error).
  const int dir = ::open(detail::folder_of(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    const int rc = ::fsync(dir), err = errno;
    ::close(dir);
    if (rc != 0 && err != EINVAL && err != EROFS)
      throw Error(path + ": written, but fsync of its folder failed: " + std::strerror(err));
  }
}

template <class Error>
void append_to_file(const std::string& path, std::string_view record) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    throw Error(path + ": cannot append: open failed: " + std::strerror(err));
  }
  struct stat before {};
  if (::fstat(fd, &before) != 0) {
    const int err = errno;
    ::close(fd);
    throw Error(path + ": cannot append: fstat failed: " + std::strerror(err));
  }
  if (const int err = detail::write_all(fd, record)) {
    // Cut a record written in part (the file ends where it ended before).
    const bool cut = ::ftruncate(fd, before.st_size) == 0;
    ::close(fd);
    throw Error(path + ": cannot append: write failed: " + std::strerror(err) +
                (cut ? " (the record was not kept)" : " (the last record may be cut short)"));
  }
  if (::close(fd) != 0) {
    const int err = errno;
    throw Error(path + ": cannot append: close failed: " + std::strerror(err));
  }
}

}  // namespace grainpack::fileio

#endif  // GRAINPACK_COMMON_FILE_IO_HPP
