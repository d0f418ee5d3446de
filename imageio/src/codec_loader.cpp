// The image module is found the way the dynamic linker finds a library: by its file name, in the
// folders the program's run path names. Each program that links imageio has a run path relative
// to itself ($ORIGIN): lib/tempus/ of the build tree, or lib/tempus/ of the prefix it is installed
// in (imageio/CMakeLists.txt), so a build tree or a prefix may be moved.
#include "codec_loader.h"

#include <dlfcn.h>

namespace imageio::detail {

namespace {

struct Loaded {
  const codec::Codec* codec = nullptr;
  std::string why;
};

Loaded load() {
  Loaded loaded;
  // Never closed: the codec, and every stream it opens, live in the module.
  void* module = dlopen(TEMPUS_IMAGEIO_MODULE, RTLD_NOW | RTLD_LOCAL);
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
