#include "overwatch/bag/byte_source.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "overwatch/bag/mcap_writer.hpp"

namespace overwatch::bag {

namespace {

void CheckRange(std::uint64_t offset, std::uint64_t size, std::uint64_t total) {
  if (offset > total || size > total - offset) {
    throw McapError(offset, "reads " + std::to_string(size) + " bytes past the end of the " +
                                std::to_string(total) + "-byte file");
  }
}

class FileSource : public ByteSource {
 public:
  explicit FileSource(const std::filesystem::path& file) : file_(file.string()) {
    fd_ = ::open(file_.c_str(), O_RDONLY | O_CLOEXEC);
    struct stat st {};
    if (fd_ < 0 || ::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
      const std::string why = fd_ < 0 ? std::strerror(errno) : "not a regular file";
      if (fd_ >= 0) ::close(fd_);
      throw BagIoError(file_ + ": cannot open: " + why);
    }
    size_ = static_cast<std::uint64_t>(st.st_size);
  }
  ~FileSource() override { ::close(fd_); }
  FileSource(const FileSource&) = delete;
  FileSource& operator=(const FileSource&) = delete;

  std::uint64_t size() const override { return size_; }

  void Read(std::uint64_t offset, std::uint64_t size, Bytes& out) const override {
    CheckRange(offset, size, size_);
    out.resize(static_cast<std::size_t>(size));  // no zero-fill when out was this large before
    std::uint64_t done = 0;
    while (done < size) {
      const ssize_t n = ::pread(fd_, out.data() + done, static_cast<std::size_t>(size - done),
                                static_cast<off_t>(offset + done));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        throw BagIoError(file_ + ": read at byte " + std::to_string(offset + done) + " failed: " +
                         (n < 0 ? std::strerror(errno) : "file shrank"));
      }
      done += static_cast<std::uint64_t>(n);
    }
  }

 private:
  std::string file_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

class BytesSource : public ByteSource {
 public:
  explicit BytesSource(Bytes bytes) : bytes_(std::move(bytes)) {}
  std::uint64_t size() const override { return bytes_.size(); }
  void Read(std::uint64_t offset, std::uint64_t size, Bytes& out) const override {
    CheckRange(offset, size, bytes_.size());
    out.assign(bytes_.begin() + static_cast<std::ptrdiff_t>(offset),
               bytes_.begin() + static_cast<std::ptrdiff_t>(offset + size));
  }

 private:
  Bytes bytes_;
};

}  // namespace

std::unique_ptr<ByteSource> OpenFileSource(const std::filesystem::path& file) {
  return std::make_unique<FileSource>(file);
}

std::unique_ptr<ByteSource> MemorySource(Bytes bytes) {
  return std::make_unique<BytesSource>(std::move(bytes));
}

}  // namespace overwatch::bag
