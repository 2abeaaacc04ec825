#include "plugins/plugin_file.hpp"

#define BOOST_DLL_USE_STD_FS
#include <fcntl.h>
#include <gelf.h>
#include <libelf.h>
#include <sys/stat.h>
#include <unistd.h>

#include <boost/dll/runtime_symbol_info.hpp>
#include <cerrno>
#include <cstring>
#include <memory>
#include <optional>
#include <string_view>

namespace manip::plugin_file {
namespace {

// A file descriptor that closes itself.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

// One ELF file opened by libelf for reading (never mapped: ELF_C_READ reads with pread, so a
// short file is an error from libelf, not a signal). Members own what they hold, so a throw
// from the constructor leaks nothing.
class ElfFile {
 public:
  explicit ElfFile(const std::string& path)
      : path_(path), fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)), elf_(nullptr, elf_end) {
    if (elf_version(EV_CURRENT) == EV_NONE)
      throw PluginError("cannot read " + path + ": libelf: " + elf_errmsg(-1));
    if (fd_.get() < 0)
      throw PluginError("cannot open library " + path + ": " + std::strerror(errno));
    struct stat info {};
    if (::fstat(fd_.get(), &info) == 0) size_ = static_cast<std::uint64_t>(info.st_size);
    elf_.reset(elf_begin(fd_.get(), ELF_C_READ, nullptr));
    if (!elf_ || elf_kind(elf_.get()) != ELF_K_ELF || gelf_getehdr(elf_.get(), &header_) == nullptr)
      throw PluginError(path + " is not a shared library: not an ELF file");
    if (header_.e_type != ET_DYN)
      throw PluginError(path + " is not a shared library: an ELF file of type " +
                        std::to_string(header_.e_type));
    // The section table is the file's last part: a copy cut short loses it first.
    const std::uint64_t table_end =
        header_.e_shoff + std::uint64_t{header_.e_shnum} * header_.e_shentsize;
    if (table_end > size_) throwCutShort(table_end);
  }

  Elf* elf() const { return elf_.get(); }
  const GElf_Ehdr& header() const { return header_; }
  std::uint64_t size() const { return size_; }
  [[noreturn]] void throwCutShort(std::uint64_t needed) const {
    throw PluginError(path_ + " is cut short: it needs " + std::to_string(needed) +
                      " bytes, the file has " + std::to_string(size_) +
                      " (an interrupted copy? build or install it again)");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw PluginError(path_ + " is damaged: " + what + " (libelf: " + elf_errmsg(-1) + ")");
  }

 private:
  std::string path_;
  Descriptor fd_;
  std::unique_ptr<Elf, decltype(&elf_end)> elf_;
  GElf_Ehdr header_{};
  std::uint64_t size_ = 0;
};

// The bytes of the section called `wanted`, or an empty view when there is none.
std::string_view sectionBytes(const ElfFile& file, std::string_view wanted) {
  std::size_t names_index = 0;
  if (elf_getshdrstrndx(file.elf(), &names_index) != 0) file.fail("no section name table");
  for (Elf_Scn* section = elf_nextscn(file.elf(), nullptr); section != nullptr;
       section = elf_nextscn(file.elf(), section)) {
    GElf_Shdr section_header;
    if (gelf_getshdr(section, &section_header) == nullptr) file.fail("a section header");
    const char* name = elf_strptr(file.elf(), names_index, section_header.sh_name);
    if (name == nullptr || wanted != name) continue;
    Elf_Data* data = elf_getdata(section, nullptr);
    if (data == nullptr || data->d_buf == nullptr) file.fail("the section " + std::string(wanted));
    return {static_cast<const char*>(data->d_buf), data->d_size};
  }
  return {};
}

// A fixed-size, NUL-padded field of the manifest; a field without its NUL is damage.
template <std::size_t N>
std::optional<std::string> textField(const char (&bytes)[N]) {
  const void* end = std::memchr(bytes, '\0', N);
  if (end == nullptr) return std::nullopt;
  return std::string(bytes, static_cast<const char*>(end));
}

}  // namespace

PluginRecord readManifest(const std::string& path) {
  const ElfFile file(path);
  const std::string_view bytes = sectionBytes(file, MANIP_PLUGIN_SECTION);
  if (bytes.empty())
    throw PluginError(path + " is not a manip plugin: it has no '" MANIP_PLUGIN_SECTION
                             "' manifest (add a MANIP_PLUGIN line; a plugin built before plugin "
                             "API version 8 must be rebuilt)");
  // The manifest opens the section; AddressSanitizer builds pad it with a red zone after it.
  PluginManifest manifest;
  if (bytes.size() < sizeof manifest)
    throw PluginError(path + " has a '" MANIP_PLUGIN_SECTION "' section of " +
                      std::to_string(bytes.size()) + " bytes, less than the manifest's " +
                      std::to_string(sizeof manifest));
  std::memcpy(&manifest, bytes.data(), sizeof manifest);
  const auto role = textField(manifest.role);
  const auto name = textField(manifest.name);
  if (kPluginManifestMagic != std::string_view(manifest.magic, sizeof manifest.magic) || !role ||
      !name)
    throw PluginError(path + " has a damaged '" MANIP_PLUGIN_SECTION "' manifest");
  return PluginRecord{*role, *name, manifest.api_version, path};
}

void checkLoadable(const std::string& path) {
  const ElfFile file(path);
  static const GElf_Ehdr own = [] {
    const ElfFile self(boost::dll::this_line_location().string());
    return self.header();
  }();
  if (file.header().e_ident[EI_CLASS] != own.e_ident[EI_CLASS] ||
      file.header().e_machine != own.e_machine)
    throw PluginError(path + " was built for another machine (ELF class " +
                      std::to_string(file.header().e_ident[EI_CLASS]) + ", machine " +
                      std::to_string(file.header().e_machine) + "; this framework has " +
                      std::to_string(own.e_ident[EI_CLASS]) + ", " + std::to_string(own.e_machine) +
                      ")");
  std::size_t count = 0;
  if (elf_getphdrnum(file.elf(), &count) != 0) file.fail("no program headers");
  for (std::size_t i = 0; i < count; ++i) {
    GElf_Phdr segment;
    if (gelf_getphdr(file.elf(), static_cast<int>(i), &segment) == nullptr)
      file.fail("program header " + std::to_string(i));
    if (segment.p_type != PT_LOAD) continue;
    const std::uint64_t end = segment.p_offset + segment.p_filesz;
    if (end < segment.p_offset || end > file.size()) file.throwCutShort(end);
  }
}

}  // namespace manip::plugin_file
