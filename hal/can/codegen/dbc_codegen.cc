// dbc_codegen: typed C++ codecs from a DBC file, at build time (the way cantools'
// generate_c_source does it, with the project's own DBC parser).
//
//   dbc_codegen --dbc hal/door.dbc --name hal/door.dbc --namespace activedoor::can::door
//               --out-dir <build>/gen --stem activedoor/can/door_codec
//
// writes <out-dir>/<stem>.h and .cc (the codecs) and <stem>_testing.h and .cc (the same codecs
// in the generic codec's terms, for tests). The DBC must load strictly. A file whose content
// did not change is not rewritten, so nothing recompiles for nothing.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "activedoor/can/dbc_parser.h"
#include "codec_emitter.h"
#include "codec_model.h"

namespace {

namespace fs = std::filesystem;
using namespace activedoor::can;

bool WriteIfChanged(const fs::path& path, const std::string& text) {
  {
    std::ifstream in(path, std::ios::binary);
    if (in) {
      std::stringstream old;
      old << in.rdbuf();
      if (old.str() == text) return true;
    }
  }
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) {
    std::fprintf(stderr, "dbc_codegen: cannot write %s\n", path.c_str());
    return false;
  }
  return true;
}

int Usage() {
  std::fprintf(stderr,
               "usage: dbc_codegen --dbc <file.dbc> --name <name in messages> --namespace <ns> "
               "--out-dir <dir> --stem <path/without/extension>\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string dbc, name, name_space, out_dir, stem;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    std::string* target = key == "--dbc"         ? &dbc
                          : key == "--name"      ? &name
                          : key == "--namespace" ? &name_space
                          : key == "--out-dir"   ? &out_dir
                          : key == "--stem"      ? &stem
                                                 : nullptr;
    if (target == nullptr) return Usage();
    *target = argv[i + 1];
  }
  if (dbc.empty() || name_space.empty() || out_dir.empty() || stem.empty()) return Usage();
  if (name.empty()) name = dbc;

  std::ifstream in(dbc, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "dbc_codegen: %s: cannot read\n", dbc.c_str());
    return 1;
  }
  std::stringstream text;
  text << in.rdbuf();
  Expected<Database> db = ParseDbc(text.str(), name, DbcOptions{.strict = true});
  if (!db) {
    std::fprintf(stderr, "dbc_codegen: %s\n", db.message().c_str());
    return 1;
  }
  auto models = codegen::BuildModel(*db);
  if (!models) {
    std::fprintf(stderr, "dbc_codegen: %s\n", models.message().c_str());
    return 1;
  }
  const codegen::EmitOptions options{name, name_space, stem + ".h", stem + "_testing.h"};
  const fs::path base = fs::path(out_dir) / stem;
  const bool ok =
      WriteIfChanged(base.string() + ".h", codegen::EmitHeader(*models, options)) &&
      WriteIfChanged(base.string() + ".cc", codegen::EmitSource(*models, options)) &&
      WriteIfChanged(base.string() + "_testing.h", codegen::EmitTestingHeader(*models, options)) &&
      WriteIfChanged(base.string() + "_testing.cc", codegen::EmitTestingSource(*models, options));
  return ok ? 0 : 1;
}
