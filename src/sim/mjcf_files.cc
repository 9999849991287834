#include "mjcf_files.h"

#include <fmt/format.h>
#include <sys/stat.h>

#include <cctype>
#include <cstddef>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "smp/files/read_file.h"
#include "smp/sim/mjcf_part.h"

namespace smp::sim {
namespace {

namespace fs = std::filesystem;

struct Tag {
  std::string name;                           // lower case as MuJoCo compares it
  std::map<std::string, std::string> values;  // attribute values, quotes removed
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The start tags of an XML text with their attributes (comments, CDATA, declarations and end
// tags skipped): enough of XML to find what an MJCF file names, not a validating parser
// (MuJoCo's own parser reports what is malformed).
std::vector<Tag> tags_of(std::string_view x) {
  std::vector<Tag> tags;
  std::size_t i = 0;
  const auto skip_to = [&](std::string_view end) {
    const std::size_t at = x.find(end, i);
    i = at == std::string_view::npos ? x.size() : at + end.size();
  };
  while ((i = x.find('<', i)) != std::string_view::npos) {
    if (x.substr(i, 4) == "<!--") {
      skip_to("-->");
      continue;
    }
    if (x.substr(i, 9) == "<![CDATA[") {
      skip_to("]]>");
      continue;
    }
    if (i + 1 < x.size() && (x[i + 1] == '?' || x[i + 1] == '!' || x[i + 1] == '/')) {
      skip_to(">");
      continue;
    }
    ++i;
    Tag t;
    const std::size_t name_end = x.find_first_of(" \t\r\n/>", i);
    t.name = lower(std::string(x.substr(i, name_end - i)));
    i = name_end;
    while (i < x.size() && x[i] != '>') {
      const std::size_t key = x.find_first_not_of(" \t\r\n/", i);
      if (key == std::string_view::npos || x[key] == '>') {
        i = key;
        break;
      }
      const std::size_t eq = x.find_first_of("=>", key);
      if (eq == std::string_view::npos || x[eq] == '>') {
        i = eq;
        break;
      }
      const std::size_t quote = x.find_first_of("\"'", eq);
      if (quote == std::string_view::npos) {
        i = x.size();
        break;
      }
      const std::size_t close = x.find(x[quote], quote + 1);
      if (close == std::string_view::npos) {
        i = x.size();
        break;
      }
      std::string k(x.substr(key, eq - key));
      while (!k.empty() && std::isspace(static_cast<unsigned char>(k.back()))) k.pop_back();
      t.values[lower(k)] = std::string(x.substr(quote + 1, close - quote - 1));
      i = close + 1;
    }
    tags.push_back(std::move(t));
  }
  return tags;
}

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
    for (const Tag& t : tags_of(text)) {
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
