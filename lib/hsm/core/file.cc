#include "hsm/core/file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hsm/core/error.h"

namespace hsm {

std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  HSM_CHECK(in.good(), IoError, path, ": cannot open: ", std::strerror(errno));
  // One read of the whole file when its size is known (regular files), else streamed.
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size >= 0) {
    std::string out(static_cast<size_t>(size), '\0');
    in.seekg(0, std::ios::beg);
    in.read(out.data(), size);
    HSM_CHECK(!in.bad() && in.gcount() == size, IoError, path, ": read error");
    return out;
  }
  in.clear();
  in.seekg(0, std::ios::beg);
  std::ostringstream ss;
  ss << in.rdbuf();
  HSM_CHECK(!in.bad(), IoError, path, ": read error");
  return ss.str();
}

bool FileExists(const std::string& path) { return std::filesystem::exists(path); }

void MakeDirs(const std::string& path) {
  if (path.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  HSM_CHECK(!ec, IoError, path, ": cannot create folder: ", ec.message());
}

std::string DirName(const std::string& path) {
  auto p = std::filesystem::path(path).parent_path().string();
  return p.empty() ? "." : p;
}

std::string JoinPath(const std::string& a, const std::string& b) {
  return (std::filesystem::path(a) / b).string();
}

void AtomicWriteFile(const std::string& path, std::string_view content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  HSM_CHECK(fd >= 0, IoError, path, ": cannot write: ", std::strerror(errno));
  size_t done = 0;
  while (done < content.size()) {
    ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string err = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      throw IoError(path + ": write failed: " + err);
    }
    done += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw IoError(path + ": flush failed: " + err);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw IoError(path + ": rename failed: " + err);
  }
}

}  // namespace hsm
