#include "gltf_memory_io.hpp"

#include <assimp/Exporter.hpp>
#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/scene.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <memory>
#include <stdexcept>

namespace rrsim::gltf_detail {
namespace {

using Files = std::map<std::string, std::string>;

// A file being written: bytes land in the map entry of its name.
class MemoryStream : public Assimp::IOStream {
 public:
  explicit MemoryStream(std::string& bytes) : bytes_(bytes) {}

  size_t Read(void* buffer, size_t size, size_t count) override {
    const size_t n = size == 0 ? 0 : std::min(count, (bytes_.size() - std::min(pos_, bytes_.size())) / size);
    if (n > 0) std::memcpy(buffer, bytes_.data() + pos_, n * size);
    pos_ += n * size;
    return n;
  }
  size_t Write(const void* buffer, size_t size, size_t count) override {
    const size_t n = size * count;
    if (pos_ + n > bytes_.size()) bytes_.resize(pos_ + n);
    if (n > 0) std::memcpy(bytes_.data() + pos_, buffer, n);
    pos_ += n;
    return count;
  }
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    // As a file does, a write may seek past the end (the GLB writer skips its header first and
    // fills it in last); the gap reads as zeros once written over.
    const size_t base = origin == aiOrigin_SET ? 0 : origin == aiOrigin_CUR ? pos_ : bytes_.size();
    pos_ = base + offset;
    return aiReturn_SUCCESS;
  }
  size_t Tell() const override { return pos_; }
  size_t FileSize() const override { return bytes_.size(); }
  void Flush() override {}

 private:
  std::string& bytes_;
  size_t pos_ = 0;
};

class MemoryIOSystem : public Assimp::IOSystem {
 public:
  explicit MemoryIOSystem(Files& files) : files_(files) {}

  bool Exists(const char* file) const override { return files_.count(file) > 0; }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    const std::string m = mode ? mode : "rb";
    if (m.find('w') != std::string::npos) {
      std::string& bytes = files_[file];
      bytes.clear();
      return new MemoryStream(bytes);  // assimp owns its streams and hands them back to Close
    }
    const auto it = files_.find(file);
    return it == files_.end() ? nullptr : new MemoryStream(it->second);
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }

 private:
  Files& files_;
};

}  // namespace

std::vector<ExportedFile> export_to_memory(const aiScene& scene, const std::string& format,
                                           const std::filesystem::path& file) {
  Files files;
  Assimp::Exporter exporter;
  exporter.SetIOHandler(new MemoryIOSystem(files));  // the exporter owns and deletes it
  if (exporter.Export(&scene, format, file.string()) != aiReturn_SUCCESS)
    throw std::runtime_error(file.string() + ": glTF export (" + format + ") failed: " + exporter.GetErrorString());
  std::vector<ExportedFile> out;
  for (auto& [name, bytes] : files) {
    const std::filesystem::path path(name);
    if (path.parent_path() != file.parent_path())
      throw std::runtime_error(file.string() + ": glTF export wrote " + name + " outside the file's folder");
    out.push_back({path, std::move(bytes)});
  }
  // The buffers first, the file that names them last: a reader never meets a dangling name.
  std::stable_partition(out.begin(), out.end(), [&](const ExportedFile& f) { return f.path != file; });
  return out;
}

}  // namespace rrsim::gltf_detail
