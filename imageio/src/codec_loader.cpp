// The image module is found the way the dynamic linker finds a library: by its file name, in the
// folders the program's run path names. Each program that links imageio has a run path relative
// to itself ($ORIGIN): lib/tempus/ of the build tree, or lib/tempus/ of the prefix it is installed
// in (imageio/CMakeLists.txt), so a build tree or a prefix may be moved.
#include "codec_loader.h"

#include <dlfcn.h>

#include <cstddef>
#include <vector>

namespace imageio::detail {

namespace {

// The folders the dynamic linker would search for a library of the program, in its order, with
// $ORIGIN expanded (glibc's RTLD_DI_SERINFO on the program's own handle). The module is opened by
// its full path from them, not by its bare name: dlopen searches the run path of the object that
// calls it, and under AddressSanitizer that is the sanitizer's runtime, which intercepts dlopen
// and has no run path to the module (the asan preset).
std::vector<std::string> programSearchPath() {
  std::vector<std::string> folders;
  void* program = dlopen(nullptr, RTLD_NOW);
  if (!program) return folders;
  Dl_serinfo size;
  if (dlinfo(program, RTLD_DI_SERINFOSIZE, &size) != 0) return folders;
  std::vector<std::max_align_t> storage(size.dls_size / sizeof(std::max_align_t) + 1);
  auto* info = reinterpret_cast<Dl_serinfo*>(storage.data());
  info->dls_size = size.dls_size;
  info->dls_cnt = size.dls_cnt;
  if (dlinfo(program, RTLD_DI_SERINFOSIZE, info) != 0 ||
      dlinfo(program, RTLD_DI_SERINFO, info) != 0)
    return folders;
  for (unsigned i = 0; i < info->dls_cnt; ++i) folders.emplace_back(info->dls_serpath[i].dls_name);
  return folders;
}

// The module from the first folder of the program's search path that holds it; else by its name,
// as the dynamic linker finds it from here (whose message then says why it was not found).
void* openModule() {
  for (const std::string& folder : programSearchPath()) {
    const std::string path =
        (folder.empty() ? std::string(".") : folder) + "/" TEMPUS_IMAGEIO_MODULE;
    if (void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) return module;
  }
  return dlopen(TEMPUS_IMAGEIO_MODULE, RTLD_NOW | RTLD_LOCAL);
}

struct Loaded {
  const codec::Codec* codec = nullptr;
  std::string why;
};

Loaded load() {
  Loaded loaded;
  // Never closed: the codec, and every stream it opens, live in the module.
  void* module = openModule();
  if (!module) {
    const char* why = dlerror();
    loaded.why =
        std::string("the image module cannot be loaded: ") + (why ? why : TEMPUS_IMAGEIO_MODULE) +
        " (a program finds it in " TEMPUS_IMAGEIO_MODULE_DIR "/ of its prefix or build tree)";
    return loaded;
  }
  using Entry = const codec::Codec* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(module, TEMPUS_IMAGEIO_ENTRY_NAME));
  if (!entry) {
    loaded.why =
        "the image module " TEMPUS_IMAGEIO_MODULE
        " is of another version than this program (it has no " TEMPUS_IMAGEIO_ENTRY_NAME ")";
    return loaded;
  }
  loaded.codec = entry();
  return loaded;
}

}  // namespace

const codec::Codec* loadCodec(std::string& why) {
  static const Loaded loaded = load();
  if (!loaded.codec) why = loaded.why;
  return loaded.codec;
}

const codec::Codec* codecFor(fileio::OutputFile& out, std::string& error) {
  std::string why;
  const codec::Codec* codec = loadCodec(why);
  if (!codec) {
    out.fail(why);
    error = out.error();
  }
  return codec;
}

}  // namespace imageio::detail
