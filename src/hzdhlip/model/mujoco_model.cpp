// Loading MuJoCo models from files and strings, with errors that name the file (mujoco_model.hpp).
#include "hzdhlip/model/mujoco_model.hpp"

#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "hzdhlip/model/mujoco_messages.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip {
namespace {

// MuJoCo's parser message on one line: "Error: X\nElement 'b', line 3" -> "X (element 'b', line 3)".
std::string oneLine(const char* err) {
  std::string s(err);
  if (s.rfind("Error: ", 0) == 0) s.erase(0, 7);
  std::string out;
  for (char c : s) {
    if (c == '\n' || c == '\r') {
      if (!out.empty() && out.back() != ' ') out += "; ";
    } else {
      out += c;
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  return out.empty() ? "cannot load the model (no reason given)" : out;
}

// A model the dynamics layer can use has at least one body with mass; `<mujoco/>` (only the
// world body) would give a total mass of 0 and a COM of 0/0.
void requireMass(const mjModel* m, const std::string& name) {
  double mass = 0;
  for (int b = 1; b < m->nbody; ++b) mass += m->body_mass[b];
  if (!(mass > 0)) {
    throw InputError(name + ": the model has no body with mass (" + std::to_string(m->nbody - 1) +
                     " bodies besides the world): expected a robot");
  }
}

// Whether `s` is well-formed UTF-8 (no overlongs, surrogates or code points past U+10FFFF).
bool validUtf8(const std::string& s) {
  size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    int n = 0;
    unsigned cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      n = 1, cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      n = 2, cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      n = 3, cp = c & 0x07;
    } else {
      return false;
    }
    if (i + static_cast<size_t>(n) >= s.size()) return false;
    for (int k = 1; k <= n; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (cc & 0x3F);
    }
    static const unsigned kMin[] = {0, 0x80, 0x800, 0x10000};
    if (cp < kMin[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += n + 1;
  }
  return true;
}

// Every name in the model (they go into JSON output and the log) is valid UTF-8.
void requireUtf8Names(const mjModel* m, const std::string& name) {
  for (int a = 0; a < m->nnames;) {
    const std::string n(m->names + a);
    if (!validUtf8(n)) {
      std::string shown;
      for (const char c : n) {
        const auto u = static_cast<unsigned char>(c);
        char buf[8];
        std::snprintf(buf, sizeof buf, u < 0x80 && u >= 0x20 ? "%c" : "\\x%02X", u);
        shown += buf;
      }
      throw InputError(name + ": name '" + shown + "' is not valid UTF-8");
    }
    a += static_cast<int>(n.size()) + 1;
  }
}

}  // namespace

MjModelPtr loadMujocoModel(const std::filesystem::path& file) {
  if (!mju_user_warning) installMujocoMessageHandlers();
  if (!std::filesystem::exists(file)) {
    throw InputError(file.string() + ": model file does not exist");
  }
  if (!std::filesystem::is_regular_file(file)) {
    throw InputError(file.string() + ": expected a model file, got a directory or special file");
  }
  std::array<char, 1024> err{};
  mjModel* m = nullptr;
  if (file.extension() == ".mjb") {
    m = mj_loadModel(file.c_str(), nullptr);
    if (!m) throw InputError(file.string() + ": MuJoCo: cannot load binary model");
  } else {
    m = mj_loadXML(file.c_str(), nullptr, err.data(), static_cast<int>(err.size()));
    if (!m) throw InputError(file.string() + ": MuJoCo: " + oneLine(err.data()));
  }
  MjModelPtr model(m);
  requireUtf8Names(model.get(), file.string());
  requireMass(model.get(), file.string());
  return model;
}

MjModelPtr loadMujocoModelFromString(const std::string& xml, const std::string& name) {
  if (!mju_user_warning) installMujocoMessageHandlers();
  // MuJoCo 2.2 loads XML from a virtual file system.
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const std::string vname = "model.xml";
  if (mj_makeEmptyFileVFS(&vfs, vname.c_str(), static_cast<int>(xml.size())) != 0) {
    mj_deleteVFS(&vfs);
    throw InputError(name + ": cannot create a virtual file for the model");
  }
  const int idx = mj_findFileVFS(&vfs, vname.c_str());
  std::memcpy(vfs.filedata[idx], xml.data(), xml.size());
  std::array<char, 1024> err{};
  mjModel* m = mj_loadXML(vname.c_str(), &vfs, err.data(), static_cast<int>(err.size()));
  mj_deleteVFS(&vfs);
  if (!m) throw InputError(name + ": MuJoCo: " + oneLine(err.data()));
  return MjModelPtr(m);
}

MjDataPtr makeData(const mjModel* m) { return MjDataPtr(mj_makeData(m)); }

std::filesystem::path defaultModelPath() { return dataDir() / "models" / "adam" / "scene.xml"; }

}  // namespace hzdhlip
