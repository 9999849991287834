#include "mjcf_files.h"

#include <fmt/format.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mjcf_tags.h"
#include "smp/files/read_file.h"
#include "smp/sim/mjcf_part.h"

namespace smp::sim {
namespace {

namespace fs = std::filesystem;

// MuJoCo's user_util.cc, mjuu_makefullname: an absolute file as it is, else in an absolute
// folder, else the model's folder + the folder + the file (concatenated, as MuJoCo does).
std::string full_name(const std::string& model_dir, const std::string& dir,
                      const std::string& file) {
  if (fs::path(file).is_absolute()) return file;
  if (fs::path(dir).is_absolute()) return dir + file;
  return model_dir + dir + file;
}

// The attributes that name a file, by element (MuJoCo 2.2.2's reader).
bool names_a_file(const std::string& element, const std::string& attribute) {
  if (element == "mesh" || element == "skin" || element == "hfield") return attribute == "file";
  if (element == "texture")
    return attribute == "file" || attribute == "fileright" || attribute == "fileleft" ||
           attribute == "fileup" || attribute == "filedown" || attribute == "filefront" ||
           attribute == "fileback";
  return false;
}

// The first token of a value of numbers that is not a finite number, and where it starts in
// the value (npos when there is none, or when a token is not a number: then the value is a name
// or a keyword, not numbers).
std::pair<std::string, std::size_t> non_finite_token(const std::string& value) {
  std::pair<std::string, std::size_t> bad{"", std::string::npos};
  std::size_t i = 0;
  while ((i = value.find_first_not_of(" \t\r\n", i)) != std::string::npos) {
    const std::size_t end = std::min(value.find_first_of(" \t\r\n", i), value.size());
    const std::string token = value.substr(i, end - i);
    char* stop = nullptr;
    const double v = std::strtod(token.c_str(), &stop);
    if (stop != token.c_str() + token.size()) return {"", std::string::npos};
    if (!std::isfinite(v) && bad.second == std::string::npos) bad = {token, i};
    i = end;
  }
  return bad;
}

class Checker {
 public:
  Checker(const std::string& file, const std::string& field) : field_(field) {
    const std::string dir = fs::path(file).parent_path().string();
    model_dir_ = dir.empty() ? "" : dir + "/";  // (MuJoCo's modelfiledir)
  }

  void xml(const std::string& path) {
    std::string text;
    try {
      text = files::read_regular_file(path, kMaxMjcfPartBytes, "an MJCF file");
    } catch (const files::ReadError& e) {
      throw std::invalid_argument(fmt::format("{}: {}", field_, e.what()));
    }
    named_.push_back(path);
    xml_bytes_ += text.size();
    if (xml_bytes_ > kMaxMjcfPartBytes)
      throw std::invalid_argument(fmt::format(
          "{}: {} with its includes is {} bytes, more than the {} bytes an MJCF part may have",
          field_, named_.front(), xml_bytes_, kMaxMjcfPartBytes));
    for (const MjcfTag& t : mjcf_tags(text)) {
      if (t.closing) continue;
      refuse_non_finite(path, text, t);
      refuse_oversize(path, text, t);
      if (t.name == "geom") ++geoms_;
      if (t.name == "compiler") {
        if (t.values.count("meshdir")) mesh_dir_ = t.values.at("meshdir");
        if (t.values.count("texturedir")) texture_dir_ = t.values.at("texturedir");
      }
      if (t.name == "include" && t.values.count("file")) {
        // MuJoCo 2.2.2 (xml.cc, mjIncludeXML) puts the model's folder before any include file,
        // an absolute one too (it then looks for "folder//abs/path").
        const std::string& named = t.values.at("file");
        if (fs::path(named).is_absolute() && !model_dir_.empty())
          throw std::invalid_argument(fmt::format(
              "{}: {}: <include file=\"{}\"> is absolute: MuJoCo 2.2 reads an include from the "
              "model's folder ({}), so name it relative to that folder",
              field_, path, named, model_dir_));
        const std::string included = model_dir_ + named;
        for (const std::string& seen : named_)
          if (seen == included) return;  // (MuJoCo refuses a repeated include itself)
        xml(included);
      }
      for (const auto& [attribute, value] : t.values)
        if (names_a_file(t.name, attribute)) assets_.push_back(value);
    }
  }

  void finish() {
    // An asset is looked for where MuJoCo would: in meshdir or texturedir, or beside the model.
    for (const std::string& asset : assets_)
      for (const std::string& dir : {mesh_dir_, texture_dir_, std::string()})
        check_asset(full_name(model_dir_, dir, asset));
    if (geoms_ > kMaxPartGeoms)
      throw std::invalid_argument(fmt::format(
          "{}: {} has {} geoms (with its includes), more than the {} a part may have: the cell "
          "could not step it in real time",
          field_, named_.front(), geoms_, kMaxPartGeoms));
  }

 private:
  // A number MuJoCo would read as NaN or infinite ("nan", "inf", "1e999"): MuJoCo 2.2 only warns
  // on stdout and compiles it (a NaN inertial position leaves the body without mass).
  void refuse_non_finite(const std::string& path, std::string_view text, const MjcfTag& t) const {
    if (t.name == "text") return;  // <custom><text data=...>: words, not numbers
    for (const auto& [attribute, value] : t.values) {
      if (attribute == "name" || attribute == "class" || attribute == "childclass" ||
          attribute.starts_with("file"))
        continue;
      const auto [bad, at] = non_finite_token(value);
      if (at == std::string::npos) continue;
      throw std::invalid_argument(fmt::format(
          "{}: {}:{}: <{} {}=\"{}\">: '{}' is not a finite number", field_, path,
          mjcf_line_column(text, t.value_at.at(attribute) + at), t.name, attribute, value, bad));
    }
  }

  // What MuJoCo allocates from an attribute's numbers rather than from the text's size: the
  // bodies of a <composite> (each with a geom: counted with the geoms), the texels of a
  // <texture>, the samples of an <hfield>, a <numeric>'s size and <size>'s counts.
  void refuse_oversize(const std::string& path, std::string_view text, const MjcfTag& t) {
    const auto product = [&](std::initializer_list<const char*> attributes) {
      double n = 1.0;  // (a double: a product of several large counts does not wrap)
      for (const char* a : attributes) {
        const auto v = t.values.find(a);
        if (v == t.values.end()) continue;
        std::size_t i = 0;
        double x = 0.0;
        while (std::sscanf(v->second.c_str() + i, "%lf", &x) == 1) {  // each number of it
          n *= std::abs(x);
          i = v->second.find_first_not_of(" \t\r\n", i);
          i = v->second.find_first_of(" \t\r\n", i);
          if (i == std::string::npos) break;
        }
      }
      return n;
    };
    const auto refuse_count = [&](const char* attribute, double n, double cap, const char* what) {
      const auto at = t.value_at.find(attribute);
      throw std::invalid_argument(fmt::format(
          "{}: {}:{}: <{}> asks for {:.0f} {}, more than the {:.0f} a part may have", field_, path,
          mjcf_line_column(text, at != t.value_at.end() ? at->second : t.offset), t.name, n, what,
          cap));
    };
    const double samples = static_cast<double>(kMaxMjcfSamples);
    if (t.name == "composite") {
      const double bodies = t.values.count("count") ? product({"count"}) : 0.0;
      if (bodies > static_cast<double>(kMaxPartGeoms))
        refuse_count("count", bodies, static_cast<double>(kMaxPartGeoms), "bodies");
      geoms_ += static_cast<std::size_t>(bodies);
    }
    if (t.name == "texture" && product({"width", "height"}) > samples)
      refuse_count("width", product({"width", "height"}), samples, "texels");
    if (t.name == "hfield" && product({"nrow", "ncol"}) > samples)
      refuse_count("nrow", product({"nrow", "ncol"}), samples, "samples");
    if (t.name == "numeric" && product({"size"}) > samples)
      refuse_count("size", product({"size"}), samples, "numbers");
    if (t.name == "size")
      for (const auto& [attribute, value] : t.values)
        if (product({attribute.c_str()}) > samples)
          refuse_count(attribute.c_str(), product({attribute.c_str()}), samples, attribute.c_str());
  }

  // A file MuJoCo would open: refused when it is there but is not a regular file or is too
  // large (a missing one is MuJoCo's to report, with the name it looked for).
  void check_asset(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return;
    try {
      files::check_regular_file(path, kMaxMjcfAssetBytes, "an MJCF asset");
    } catch (const files::ReadError& e) {
      throw std::invalid_argument(fmt::format("{}: {}", field_, e.what()));
    }
    named_.push_back(path);
  }

  std::string field_;
  std::string model_dir_;
  std::string mesh_dir_, texture_dir_;
  std::vector<std::string> assets_;
  std::vector<std::string> named_;  // every file checked, as MuJoCo would open it
  std::size_t xml_bytes_ = 0;       // the model's file and its includes, together
  std::size_t geoms_ = 0;           // <geom> elements in them
};

}  // namespace

void check_mjcf_files(const std::string& file, const std::string& field) {
  Checker c(file, field);
  c.xml(file);
  c.finish();
}

}  // namespace smp::sim
