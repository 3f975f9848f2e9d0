#include "io/collective.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "core/config_reader.hpp"

namespace turbid {

std::string broadcast_string(const std::string& s, MPI_Comm comm, int root) {
  int rank = 0, n = int(s.size());
  MPI_Comm_rank(comm, &rank);
  MPI_Bcast(&n, 1, MPI_INT, root, comm);
  std::string out = rank == root ? s : std::string(std::size_t(n), '\0');
  MPI_Bcast(out.data(), n, MPI_CHAR, root, comm);
  return out;
}

void on_every_rank(MPI_Comm comm, const std::function<void()>& part) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  std::string error;
  int kind = 0;  // 1: ConfigError, 2: any other
  try {
    part();
  } catch (const ConfigError& e) {
    error = e.what();
    kind = 1;
  } catch (const std::exception& e) {
    error = e.what();
    kind = 2;
  }
  const int mine = kind ? rank : size;
  int first = size;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == size) return;
  MPI_Bcast(&kind, 1, MPI_INT, first, comm);
  const std::string message = broadcast_string(error, comm, first);
  if (kind == 1) throw ConfigError(message);
  throw IoError(size > 1 && first != 0 ? "rank " + std::to_string(first) + ": " + message : message);
}

std::string os_error(const std::string& what) { return what + ": " + std::strerror(errno); }

void write_file_durable(const std::string& path, const std::string& data) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(os_error("cannot create " + path));
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string e = os_error("cannot write " + path);
      ::close(fd);
      throw std::runtime_error(e);
    }
    done += std::size_t(n);
  }
  if (::fsync(fd) != 0) {
    const std::string e = os_error("cannot write " + path + " to disk (fsync)");
    ::close(fd);
    throw std::runtime_error(e);
  }
  if (::close(fd) != 0) throw std::runtime_error(os_error("cannot close " + path));
}

namespace {
void sync_path(const std::string& path, int flags, const char* what) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(os_error(std::string("cannot open ") + what + " " + path + " to sync it"));
  const bool ok = ::fsync(fd) == 0;
  const std::string e = ok ? "" : os_error(std::string("cannot write ") + what + " " + path + " to disk (fsync)");
  ::close(fd);
  if (!ok) throw std::runtime_error(e);
}
}  // namespace

void sync_file(const std::string& path) { sync_path(path, O_RDONLY, "file"); }

void write_binary_durable(const std::string& path, const std::function<void(std::ostream&)>& write) {
  {
    std::ofstream file(path, std::ios::binary);
    if (!file) throw std::runtime_error(os_error("cannot create checkpoint file " + path));
    write(file);
    file.flush();
    if (!file) throw std::runtime_error(os_error("cannot write checkpoint file " + path));
  }
  sync_file(path);
}
void sync_folder(const std::string& path) { sync_path(path, O_RDONLY | O_DIRECTORY, "folder"); }

}  // namespace turbid
