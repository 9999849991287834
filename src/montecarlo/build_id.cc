#include "smp/montecarlo/build_id.h"

#include <elf.h>
#include <fmt/format.h>
#include <link.h>

#include <string_view>

#include "smp/montecarlo/file_digest.h"
#include "smp/version.h"

namespace smp::montecarlo {
namespace {

// The linker's GNU build ID of the executable (ld --build-id, Debian's default): a hash of its
// contents, in hex; empty when it has none.
std::string gnu_build_id() {
  std::string id;
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* out) -> int {
        for (int i = 0; i < info->dlpi_phnum; ++i) {
          const ElfW(Phdr)& ph = info->dlpi_phdr[i];
          if (ph.p_type != PT_NOTE) continue;
          const char* p = reinterpret_cast<const char*>(info->dlpi_addr + ph.p_vaddr);
          const char* end = p + ph.p_memsz;
          while (p + sizeof(ElfW(Nhdr)) <= end) {
            const auto* note = reinterpret_cast<const ElfW(Nhdr)*>(p);
            const char* name = p + sizeof(ElfW(Nhdr));
            const char* desc = name + ((note->n_namesz + 3) & ~3u);
            if (note->n_type == NT_GNU_BUILD_ID && note->n_namesz == 4 &&
                std::string_view(name, 3) == "GNU") {
              auto& s = *static_cast<std::string*>(out);
              for (unsigned k = 0; k < note->n_descsz; ++k)
                s += fmt::format("{:02x}", static_cast<unsigned char>(desc[k]));
              return 1;
            }
            p = desc + ((note->n_descsz + 3) & ~3u);
          }
        }
        return 1;  // the first object is the executable itself: stop there
      },
      &id);
  return id;
}

}  // namespace

const std::string& build_id() {
  static const std::string id = [] {
    const std::string version(smp::version());
    std::string build = gnu_build_id();
    if (build.empty())  // no note: the executable's own bytes (Linux: /proc/self/exe)
      build = file_sha256("/proc/self/exe").value_or("");
    return build.empty() ? version : fmt::format("{}+{}", version, build.substr(0, 16));
  }();
  return id;
}

}  // namespace smp::montecarlo
