#include "io/mesh_io.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <map>

#include "io/export.h"
#include "io/text_scan.h"
#include "io/write_common.h"

namespace topmod {

namespace {

[[noreturn]] void unknown_type(const std::string& path) {
  const std::string ext = lower_extension(path);
  throw IoError(path + ": " + (ext.empty() ? std::string("no file extension") : "unknown file type '" + ext + "'") +
                " (known: .obj, .off, .dlfl, .gltf, .glb, .stl, .ply)");
}

std::string errno_text(int e) { return std::strerror(e); }

// folder_of("dir/name.obj") = "dir" ("" for a bare name); file_stem("dir/name.obj") = "name".
std::string folder_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash == 0 ? 1 : slash);
}
std::string file_stem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

// A regular file mapped read-only: the readers scan the page cache in place, without
// the copy (and the zero-fill) of reading into a buffer.
class MappedFile {
 public:
  explicit MappedFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return;
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
      void* p = ::mmap(nullptr, size_t(st.st_size), PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
      if (p != MAP_FAILED) {
        data_ = p;
        size_ = size_t(st.st_size);
        ::madvise(p, size_, MADV_SEQUENTIAL);
      }
    }
    ::close(fd);
  }
  ~MappedFile() {
    if (data_) ::munmap(data_, size_);
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  bool ok() const { return data_ != nullptr; }
  std::string_view text() const { return {static_cast<const char*>(data_), size_}; }

 private:
  void* data_ = nullptr;
  size_t size_ = 0;
};

}  // namespace

bool parse_normals_option(std::string_view text, WriteOptions& options) {
  if (text == "none" || text == "flat" || text == "smooth") {
    options.normals = text == "none" ? NormalsMode::none : text == "flat" ? NormalsMode::flat : NormalsMode::smooth;
    return true;
  }
  constexpr std::string_view prefix = "crease=";
  if (!text.starts_with(prefix)) return false;
  const std::string_view num = text.substr(prefix.size());
  double deg = 0;
  const auto [end, ec] = std::from_chars(num.data(), num.data() + num.size(), deg);
  if (num.empty() || ec != std::errc() || end != num.data() + num.size() || !(deg >= 0 && deg <= 180)) return false;
  options.normals = NormalsMode::crease;
  options.crease_angle = deg;
  return true;
}

std::string lower_extension(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  for (char& c : ext) c = char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return ext;
}

std::string read_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw IoError(path + ": cannot open: " + errno_text(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    throw IoError(path + ": cannot read: " + errno_text(e));
  }
  if (S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw IoError(path + ": is a folder, not a file");
  }
  std::string data;
  // One read of the whole file when its size is known; pipes and the like grow.
  if (S_ISREG(st.st_mode) && st.st_size > 0) data.resize(size_t(st.st_size));
  size_t len = 0;
  while (true) {
    if (len == data.size()) data.resize(std::max<size_t>(data.size() * 2, 1 << 16));
    const ssize_t n = ::read(fd, data.data() + len, data.size() - len);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      throw IoError(path + ": cannot read: " + errno_text(e));
    }
    if (n == 0) break;
    len += size_t(n);
  }
  ::close(fd);
  data.resize(len);
  return data;
}

namespace {

// A temporary file beside the target (so that rename() replaces the target in one
// step), removed again unless commit() renames it over the target.
class TempFile {
 public:
  explicit TempFile(const std::string& path) : path_(path) {
    if (path.empty()) throw IoError("cannot write: no file name given");
    if (path.back() == '/') throw IoError(path + ": is a folder, not a file");
    static std::atomic<unsigned> counter{0};
    for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
      tmp_ = path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
      fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd_ < 0 && errno != EEXIST) throw IoError(path + ": cannot write: " + errno_text(errno));
    }
    if (fd_ < 0) throw IoError(path + ": cannot write: no free name for a temporary file");
    // Keep the permissions of a file being replaced.
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) ::fchmod(fd_, st.st_mode & 07777);
  }
  ~TempFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_) ::unlink(tmp_.c_str());
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  void write(std::string_view data) {
    const char* p = data.data();
    size_t left = data.size();
    while (left > 0) {
      const ssize_t n = ::write(fd_, p, left);
      if (n < 0) {
        if (errno == EINTR) continue;
        throw IoError(path_ + ": cannot write: " + errno_text(errno));
      }
      p += n;
      left -= size_t(n);
    }
  }
  void commit() {
    const int fd = fd_;
    fd_ = -1;
    // On the disk before it takes the old file's name: after a crash of the machine (not
    // only of the process) the name then holds the old contents or the new, never a hole.
    if (::fsync(fd) != 0) {
      const int e = errno;
      ::close(fd);
      throw IoError(path_ + ": cannot write: " + errno_text(e));
    }
    if (::close(fd) != 0) throw IoError(path_ + ": cannot write: " + errno_text(errno));
    if (::rename(tmp_.c_str(), path_.c_str()) != 0)
      throw IoError(path_ + ": cannot replace the file: " + errno_text(errno));
    committed_ = true;
  }

 private:
  std::string path_, tmp_;
  int fd_ = -1;
  bool committed_ = false;
};

}  // namespace

void write_file_atomically(const std::string& path, std::string_view contents) {
  TempFile file(path);
  file.write(contents);
  file.commit();
}

void io_detail::write_file_atomically(const std::string& path,
                                      const std::function<void(io_detail::ChunkWriter&)>& produce) {
  TempFile file(path);
  io_detail::ChunkWriter out([&file](std::string_view chunk) { file.write(chunk); });
  produce(out);
  out.flush();
  file.commit();
}

namespace {

bool is_regular_file(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string beside(const std::string& file, const std::string& name) {
  if (!name.empty() && name[0] == '/') return name;
  const std::string folder = folder_of(file);
  return folder.empty() ? name : folder == "/" ? "/" + name : folder + "/" + name;
}

std::string bare_name(const std::string& path) {
  const size_t slash = path.find_last_of("/\\");
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The .mtl an OBJ names, when it is beside the OBJ: its materials' colours and images
// go on the mesh (materials no face uses join the table, so that they are written back).
// A missing library is a warning; the material names stay.
void read_material_library(const std::string& obj_path, ReadResult& r) {
  const std::string mtl_path = beside(obj_path, r.mtllib);
  if (!is_regular_file(mtl_path)) {
    r.warnings.push_back(obj_path + ": material library '" + r.mtllib + "'" +
                         " not found beside the file: the material names are kept, without colours or images");
    return;
  }
  for (const MtlMaterial& m : read_mtl_text(read_file(mtl_path), mtl_path)) {
    Mesh::MaterialLook look;
    look.kd = m.kd;
    // The image as found from here: the path in the .mtl is relative to the .mtl's folder.
    if (!m.map_kd.empty()) look.map_kd = beside(mtl_path, m.map_kd);
    r.mesh.set_material_look(r.mesh.add_material(m.name), look);
  }
}

}  // namespace

ReadResult read_mesh(const std::string& path, const ReadOptions& options) {
  const std::string ext = lower_extension(path);
  if (ext != ".obj" && ext != ".off" && ext != ".dlfl" && ext != ".gltf" && ext != ".glb" && ext != ".stl" &&
      ext != ".ply")
    unknown_type(path);
  // A file that cannot be mapped (empty, a pipe, ...) is read the ordinary way, which
  // also words the error when it cannot be opened at all.
  const MappedFile mapped(path);
  std::string buffer;
  std::string_view text;
  if (mapped.ok()) {
    text = mapped.text();
  } else {
    buffer = read_file(path);
    text = buffer;
  }
  // Export formats (io/export.h).
  if (ext == ".gltf" || ext == ".glb") return read_gltf_bytes(text, path, folder_of(path), options);
  if (ext == ".stl") return read_stl_bytes(text, path, options);
  if (ext == ".ply") return read_ply_bytes(text, path, options);
  if (ext == ".obj") {
    ReadResult r = read_obj_text(text, path, options);
    if (!r.mtllib.empty()) read_material_library(path, r);
    return r;
  }
  if (ext == ".off") return read_off_text(text, path, options);
  return read_dlfl_text(text, path);
}

std::vector<std::string> write_mesh(const std::string& path, const Mesh& mesh, const WriteOptions& options) {
  const std::string ext = lower_extension(path);
  std::vector<std::string> warnings;
  std::string text;
  if (ext == ".obj") {
    std::string mtllib = options.mtllib;
    if (!options.texture_image.empty()) {
      // A textured OBJ: its .mtl beside it first (io/export.h).
      mtllib = options.mtllib.empty() ? file_stem(path) + ".mtl" : options.mtllib;
      if (!mesh.has_texcoords()) warnings.push_back("the mesh has no texture coordinates for the texture image");
      write_file_atomically(folder_of(path).empty() ? mtllib : folder_of(path) + "/" + mtllib,
                            write_mtl_text(mesh, options.texture_image));
    }
    // Written as it is produced: the text never sits whole in memory.
    io_detail::write_file_atomically(
        path, [&](io_detail::ChunkWriter& out) { io_detail::write_obj(out, mesh, options, &warnings, mtllib); });
    for (std::string& w : warnings) w = path + ": " + w;
    return warnings;
  } else if (ext == ".gltf" || ext == ".glb")
    text = write_gltf_bytes(mesh, options, ext == ".glb", folder_of(path), &warnings);
  else if (ext == ".stl")
    text = write_stl_bytes(mesh, options.ascii, &warnings, options.up);
  else if (ext == ".ply")
    text = write_ply_bytes(mesh, options.ascii, &warnings, options.up, options.normals != NormalsMode::none);
  else if (ext == ".off")
    text = write_off_text(mesh, &warnings);
  else if (ext == ".dlfl")
    text = write_dlfl_text(mesh, options.mtllib);
  else
    unknown_type(path);
  write_file_atomically(path, text);
  for (std::string& w : warnings) w = path + ": " + w;
  return warnings;
}

}  // namespace topmod

namespace topmod {

namespace {

bool has_material_table(const Mesh& mesh) {
  if (mesh.material_names().size() > 1 || mesh.has_materials()) return true;
  for (const Mesh::MaterialLook& look : mesh.material_looks())
    if (look != Mesh::MaterialLook{}) return true;
  return false;
}

// Copies each material's image beside `obj_path` under its bare name (atomically; a
// file that is already there, the same one, is left alone).
void copy_material_images(const std::string& obj_path, const Mesh& mesh, std::vector<std::string>& warnings) {
  std::vector<std::string> done;
  for (const Mesh::MaterialLook& look : mesh.material_looks()) {
    if (look.map_kd.empty() || std::find(done.begin(), done.end(), look.map_kd) != done.end()) continue;
    done.push_back(look.map_kd);
    const std::string target = beside(obj_path, bare_name(look.map_kd));
    struct stat from {
    }, to{};
    if (::stat(look.map_kd.c_str(), &from) != 0 || !S_ISREG(from.st_mode)) {
      warnings.push_back(obj_path + ": image '" + look.map_kd + "'" +
                         " not found: the .mtl names it, but it is not copied beside the file");
      continue;
    }
    if (::stat(target.c_str(), &to) == 0 && to.st_dev == from.st_dev && to.st_ino == from.st_ino) continue;
    try {
      write_file_atomically(target, read_file(look.map_kd));
    } catch (const IoError& e) {
      warnings.push_back(std::string(e.what()) + " (the image is not copied)");
    }
  }
}

}  // namespace

namespace {

// True when `mtl_path` is an MTL file that already defines every material of the mesh
// as written now (Kd, and map_Kd by bare name): saving an OBJ over itself then leaves
// its library as the user wrote it, with what TopMod does not read (other maps, Ns, ...).
bool library_says_the_same(const std::string& mtl_path, const Mesh& mesh) {
  if (!is_regular_file(mtl_path)) return false;
  std::vector<MtlMaterial> existing;
  try {
    existing = read_mtl_text(read_file(mtl_path), mtl_path);
  } catch (const IoError&) {
    return false;
  }
  const std::vector<std::string>& names = mesh.material_names();
  for (uint32_t i = 0; i < names.size(); ++i) {
    const Mesh::MaterialLook& look = mesh.material_look(i);
    const auto it =
        std::find_if(existing.begin(), existing.end(), [&](const MtlMaterial& m) { return m.name == names[i]; });
    if (it == existing.end()) {
      if (look == Mesh::MaterialLook{}) continue;  // undefined reads back as the default look
      return false;
    }
    if (!(it->kd == look.kd) || it->map_kd != bare_name(look.map_kd)) return false;
  }
  return true;
}

}  // namespace

// glTF with the materials' own images, when no --texture names one for all: a .gltf
// refers to each beside itself (copied there), a .glb embeds it; a missing image is a
// warning, and its material keeps its colour.
std::vector<std::string> export_gltf_with_images(const std::string& path, const Mesh& mesh, WriteOptions options) {
  std::vector<std::string> warnings;
  std::map<std::string, std::string> written_as;  // image path -> what the glTF names
  options.material_images.assign(mesh.material_names().size(), "");
  for (uint32_t m = 0; m < mesh.material_names().size(); ++m) {
    const std::string& image = mesh.material_look(m).map_kd;
    if (image.empty()) continue;
    if (auto it = written_as.find(image); it != written_as.end()) {
      options.material_images[m] = it->second;
      continue;
    }
    std::string& as = written_as[image];
    if (!is_regular_file(image)) {
      warnings.push_back(path + ": image '" + image + "' not found: material '" + mesh.material_names()[m] +
                         "' written without it");
    } else if (lower_extension(path) == ".glb") {
      char absolute[PATH_MAX];
      as = ::realpath(image.c_str(), absolute) ? std::string(absolute) : image;
    } else {
      const std::string target = beside(path, bare_name(image));
      struct stat from {
      }, to{};
      ::stat(image.c_str(), &from);
      if (!(::stat(target.c_str(), &to) == 0 && to.st_dev == from.st_dev && to.st_ino == from.st_ino))
        write_file_atomically(target, read_file(image));
      as = bare_name(image);
    }
    options.material_images[m] = as;
  }
  for (std::string& w : write_mesh(path, mesh, options)) warnings.push_back(std::move(w));
  return warnings;
}

std::vector<std::string> export_mesh(const std::string& path, const Mesh& mesh, const WriteOptions& options) {
  const std::string ext = lower_extension(path);
  const bool own_image = std::any_of(mesh.material_looks().begin(), mesh.material_looks().end(),
                                     [](const Mesh::MaterialLook& l) { return !l.map_kd.empty(); });
  if ((ext == ".gltf" || ext == ".glb") && options.texture_image.empty() && own_image && mesh.has_texcoords())
    return export_gltf_with_images(path, mesh, options);
  if (ext != ".obj" || !options.texture_image.empty() || !has_material_table(mesh))
    return write_mesh(path, mesh, options);
  // Named after the output, never the input's library (which may sit in the same folder).
  WriteOptions with_library = options;
  with_library.mtllib = file_stem(path) + ".mtl";
  std::vector<std::string> warnings;
  copy_material_images(path, mesh, warnings);
  const std::string mtl_path = beside(path, with_library.mtllib);
  if (!library_says_the_same(mtl_path, mesh)) write_file_atomically(mtl_path, write_mtl_text(mesh, ""));
  for (std::string& w : write_mesh(path, mesh, with_library)) warnings.push_back(std::move(w));
  return warnings;
}

}  // namespace topmod
