/* SPDX-License-Identifier: BSD-3-Clause
 * LD_PRELOAD shim for tests/reliability/fs_faults.py: makes the Nth and every later call of one
 * kind (write, fsync, rename or open for writing) on a file under one folder fail with a chosen
 * errno, as a disk that fills up or a device that fails would. Environment:
 *   GP_FAULT_DIR    absolute folder; only calls on files under it count
 *   GP_FAULT_CALL   write | fsync | rename | open
 *   GP_FAULT_N      the first call to fail (1-based); 0 or unset: none fails, calls are counted
 *   GP_FAULT_ERRNO  ENOSPC (default) | EIO | EROFS | ENOENT (the folder removed)
 *   GP_FAULT_COUNT  a file to which each process appends the number of calls it counted, at exit
 * Built only for the tests. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static atomic_long counted;

static const char* env(const char* k) {
  const char* v = getenv(k);
  return v && *v ? v : NULL;
}

static int kind_is(const char* kind) {
  const char* c = env("GP_FAULT_CALL");
  return c && strcmp(c, kind) == 0;
}

static int under_dir(const char* path) {
  const char* dir = env("GP_FAULT_DIR");
  if (!dir || !path) return 0;
  char abs[4096];
  if (path[0] != '/') {
    char cwd[2048];
    if (!getcwd(cwd, sizeof cwd)) return 0;
    snprintf(abs, sizeof abs, "%s/%s", cwd, path);
    path = abs;
  }
  const size_t n = strlen(dir);
  return strncmp(path, dir, n) == 0 && (path[n] == '/' || path[n] == 0);
}

static int fd_under_dir(int fd) {
  if (fd <= 2 || !env("GP_FAULT_DIR")) return 0;
  char link[64], target[4096];
  snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = readlink(link, target, sizeof target - 1);
  if (n <= 0) return 0;
  target[n] = 0;
  return target[0] == '/' && under_dir(target);  /* not "pipe:[...]" or "socket:[...]" */
}

/* Counts a call that matches; returns 1 if it must fail (errno set). */
static int fault_now(void) {
  const long k = atomic_fetch_add(&counted, 1) + 1;
  const char* n = env("GP_FAULT_N");
  const long first = n ? atol(n) : 0;
  if (first <= 0 || k < first) return 0;
  const char* e = env("GP_FAULT_ERRNO");
  errno = !e || strcmp(e, "ENOSPC") == 0 ? ENOSPC : strcmp(e, "EIO") == 0 ? EIO : strcmp(e, "EROFS") == 0 ? EROFS : strcmp(e, "ENOENT") == 0 ? ENOENT : ENOSPC;
  return 1;
}

__attribute__((destructor)) static void report(void) {
  const char* path = env("GP_FAULT_COUNT");
  if (!path) return;
  FILE* f = fopen(path, "a");  /* MPI's helper process has the shim too */
  if (f) {
    fprintf(f, "%ld\n", (long)atomic_load(&counted));
    fclose(f);
  }
}

typedef ssize_t (*write_fn)(int, const void*, size_t);
typedef int (*fsync_fn)(int);
typedef int (*rename_fn)(const char*, const char*);
typedef int (*open_fn)(const char*, int, ...);
#define NEXT(name, type) static type next_##name; if (!next_##name) next_##name = (type)dlsym(RTLD_NEXT, #name)

ssize_t write(int fd, const void* buf, size_t len) {
  NEXT(write, write_fn);
  if (kind_is("write") && fd_under_dir(fd) && fault_now()) return -1;
  return next_write(fd, buf, len);
}

int fsync(int fd) {
  NEXT(fsync, fsync_fn);
  if (kind_is("fsync") && fd_under_dir(fd) && fault_now()) return -1;
  return next_fsync(fd);
}

int rename(const char* from, const char* to) {
  NEXT(rename, rename_fn);
  if (kind_is("rename") && under_dir(to) && fault_now()) return -1;
  return next_rename(from, to);
}

static int opens_for_writing(int flags) { return (flags & (O_WRONLY | O_RDWR | O_CREAT | O_TRUNC | O_APPEND)) != 0; }

/* open and open64 alike: the mode is there only when the flags create a file. */
#define OPEN_SHIM(name)                                                                           \
  int name(const char* path, int flags, ...) {                                                    \
    NEXT(name, open_fn);                                                                          \
    mode_t mode = 0;                                                                              \
    if (flags & (O_CREAT | O_TMPFILE)) {                                                          \
      va_list ap;                                                                                 \
      va_start(ap, flags);                                                                        \
      mode = va_arg(ap, mode_t);                                                                  \
      va_end(ap);                                                                                 \
    }                                                                                             \
    if (kind_is("open") && opens_for_writing(flags) && under_dir(path) && fault_now()) return -1; \
    return next_##name(path, flags, mode);                                                        \
  }
OPEN_SHIM(open)
OPEN_SHIM(open64)
