#include "yaml_reader.hpp"

#include <yaml-cpp/eventhandler.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "manip/config.hpp"
#include "manip/plugin_params.hpp"
#include "manip/types.hpp"
#include "manip/utf8.hpp"

namespace manip {
namespace {

// Checks the shape of a document from the parser's events, before any tree exists: yaml-cpp
// gives an alias the very node its anchor names, and registers that node as soon as it opens,
// so `&a [*a]` builds a list that contains itself. Nothing may walk such a tree, so the check
// cannot be a walk over it. The events also tell where the offending alias is, which the tree
// does not (an alias node carries the mark of its anchor).
class StructureGuard final : public YAML::EventHandler {
 public:
  explicit StructureGuard(const YamlReader& reader) : reader_(reader) {}

  void OnDocumentStart(const YAML::Mark& mark) override { start_ = mark; }
  const YAML::Mark& start() const { return start_; }
  void OnDocumentEnd() override {}
  void OnAnchor(const YAML::Mark&, const std::string& name) override { anchor_name_ = name; }
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string&) override {
    leaf(mark, anchor);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapEnd() override { close(); }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    // The parser itself refuses aliases to anchors it has not seen.
    const Anchor& target = anchors_.at(anchor);
    if (!target.extent)
      reader_.fail(mark, "alias '*" + target.name + "' is inside the node it refers to (anchor '&" +
                             target.name + "' at line " + std::to_string(target.mark.line + 1) +
                             ", column " + std::to_string(target.mark.column + 1) +
                             "): recursive aliases are not allowed");
    if (open_.size() + static_cast<std::size_t>(target.extent->levels) >
        static_cast<std::size_t>(YamlReader::kMaxDepth))
      reader_.fail(mark,
                   deeperThanTheLimit() + " with what alias '*" + target.name + "' brings in");
    aliased_nodes_ += target.extent->nodes;
    if (aliased_nodes_ > YamlReader::kMaxAliasedNodes)
      reader_.fail(mark, "aliases expand the document by more than " +
                             std::to_string(YamlReader::kMaxAliasedNodes) +
                             " nodes (reached at alias '*" + target.name + "')");
    finish(YAML::NullAnchor, *target.extent);
  }

 private:
  // What a walk over a node meets: levels of mappings and lists (0 for a scalar), and nodes.
  struct Extent {
    int levels = 0;
    std::size_t nodes = 1;
  };
  struct Open {
    YAML::anchor_t anchor;
    Extent extent;  // so far
  };
  struct Anchor {
    std::string name;
    YAML::Mark mark;
    std::optional<Extent> extent;  // set once the anchored node is complete
  };

  static std::string deeperThanTheLimit() {
    return "mappings and lists are nested more than " + std::to_string(YamlReader::kMaxDepth) +
           " levels deep";
  }
  void define(const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (anchor != YAML::NullAnchor) anchors_[anchor] = {std::exchange(anchor_name_, {}), mark, {}};
  }
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor) {
    define(mark, anchor);
    finish(anchor, Extent{});
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor) {
    define(mark, anchor);
    if (open_.size() >= static_cast<std::size_t>(YamlReader::kMaxDepth))
      reader_.fail(mark, deeperThanTheLimit());
    open_.push_back({anchor, Extent{1, 1}});
  }
  void close() {
    const Open done = open_.back();
    open_.pop_back();
    finish(done.anchor, done.extent);
  }
  void finish(YAML::anchor_t anchor, const Extent& extent) {
    if (anchor != YAML::NullAnchor) anchors_[anchor].extent = extent;
    if (open_.empty()) return;
    Extent& parent = open_.back().extent;
    parent.levels = std::max(parent.levels, extent.levels + 1);
    parent.nodes += extent.nodes;
  }

  const YamlReader& reader_;
  YAML::Mark start_;
  std::string anchor_name_;  // announced just before the node it names
  std::vector<Open> open_;
  std::unordered_map<YAML::anchor_t, Anchor> anchors_;
  std::size_t aliased_nodes_ = 0;
};

// Only after StructureGuard: the recursion is then at most kMaxDepth deep and finite.
// Also the depth limit for text that had no guard (no aliases: the tree is what the text
// says, and yaml-cpp's own recursion limit bounds the walk).
void rejectDuplicateKeys(const YamlReader& reader, const YAML::Node& node, int depth) {
  if ((node.IsMap() || node.IsSequence()) && depth >= YamlReader::kMaxDepth)
    reader.fail(node, "mappings and lists are nested more than " +
                          std::to_string(YamlReader::kMaxDepth) + " levels deep");
  if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& entry : node) {
      if (!seen.insert(entry.first.Scalar()).second)
        reader.fail(entry.first, "duplicate key '" + entry.first.Scalar() + "'");
      rejectDuplicateKeys(reader, entry.second, depth + 1);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) rejectDuplicateKeys(reader, item, depth + 1);
  }
}

// What a path that is not a readable regular file is instead, for the message.
std::string whyNotAFile(const std::string& file) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(file, error);
  if (error && error != std::errc::no_such_file_or_directory)
    return "cannot read it: " + error.message();
  switch (status.type()) {
    case fs::file_type::not_found:
      return "no such file";
    case fs::file_type::directory:
      return "is a directory, not a file";
    case fs::file_type::character:
      return "is a character device, not a file";
    case fs::file_type::block:
      return "is a block device, not a file";
    case fs::file_type::fifo:
      return "is a FIFO, not a file";
    case fs::file_type::socket:
      return "is a socket, not a file";
    case fs::file_type::regular:
      return "cannot open it for reading (permissions?)";
    default:
      return "is not a regular file";
  }
}

// Reads at most the limit, whatever the file system says its size is (files in /proc say 0).
std::string readLimited(const std::string& file) {
  std::error_code error;
  std::ifstream in(file, std::ios::binary);
  if (!std::filesystem::is_regular_file(file, error) || !in)
    throw ConfigError(file, 0, 0, whyNotAFile(file));
  const auto tooLarge = [&] {
    return ConfigError(file, 0, 0,
                       "file is too large (more than " +
                           std::to_string(YamlReader::kMaxFileBytes >> 20) +
                           " MiB, the limit for a YAML input)");
  };
  const std::uintmax_t size = std::filesystem::file_size(file, error);
  if (!error && size > YamlReader::kMaxFileBytes) throw tooLarge();
  std::string text;
  std::vector<char> chunk(std::size_t{1} << 16);
  while (in.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) || in.gcount() > 0) {
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > YamlReader::kMaxFileBytes) throw tooLarge();
  }
  return text;
}

}  // namespace

YamlReader::YamlReader(std::string file) : file_(std::move(file)) {}

YAML::Node YamlReader::load() const { return parse(readLimited(file_)); }

// YAML text is Unicode (YAML 1.2, 5.2), and every name read from it may end up in JSON.
static void requireUtf8(const YamlReader& reader, const std::string& text) {
  const auto bad = firstInvalidUtf8(text);
  if (!bad) return;
  YAML::Mark mark;
  mark.line = 0;
  std::size_t line_begin = 0;
  for (std::size_t i = 0; i < *bad; ++i)
    if (text[i] == '\n') {
      ++mark.line;
      line_begin = i + 1;
    }
  mark.column = static_cast<int>(*bad - line_begin);
  char byte[8];
  std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[*bad]));
  reader.fail(
      mark, std::string("the text is not valid UTF-8 (byte ") + byte + "); save the file as UTF-8");
}

YAML::Node YamlReader::parse(const std::string& text) const {
  if (text.size() > kMaxFileBytes)
    throw ConfigError(file_, 0, 0, "text is too large for a YAML input");
  requireUtf8(*this, text);
  YAML::Node root;
  try {
    {
      // The guard reads the first document's events before any tree is built (aliases can
      // make a tree no walk finishes); one more call says whether a second document follows.
      // Not YAML::LoadAll: on some malformed text it parses empty documents without end.
      std::istringstream in(text);
      YAML::Parser parser(in);
      StructureGuard guard(*this);
      parser.HandleNextDocument(guard);
      StructureGuard second(*this);
      if (parser.HandleNextDocument(second))
        fail(second.start(), "a second YAML document ('---'): a file holds one document");
    }
    // Parsed a second time: the tree builder yaml-cpp uses is private, and only it sets marks.
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file_, e.mark.line + 1, e.mark.column + 1, "invalid YAML: " + e.msg);
  }
  rejectDuplicateKeys(*this, root, 0);
  return root;
}

std::string YamlReader::where(const YAML::Node& node) const {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return file_ + ": ";
  return file_ + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1) + ": ";
}

void YamlReader::fail(const YAML::Node& node, const std::string& what) const {
  fail(node.Mark(), what);
}

void YamlReader::fail(const YAML::Mark& mark, const std::string& what) const {
  if (mark.line < 0) throw ConfigError(file_, 0, 0, what);
  throw ConfigError(file_, mark.line + 1, mark.column + 1, what);
}

void YamlReader::requireMap(const YAML::Node& node, const std::string& what) const {
  if (!node.IsMap()) fail(node, what + " must be a mapping");
}

void YamlReader::rejectUnknownKeys(const YAML::Node& map, const std::set<std::string>& known,
                                   const std::string& what) const {
  requireMap(map, what);
  if (const auto key = unknownKey(map, known))
    fail(*key, "unknown key '" + key->Scalar() + "' in " + what +
                   " (expected one of: " + listOf(known) + ")");
}

std::optional<YAML::Node> YamlReader::unknownKey(const YAML::Node& map,
                                                 const std::set<std::string>& known) {
  if (!map.IsMap()) return std::nullopt;
  for (const auto& entry : map)
    if (!known.contains(entry.first.Scalar())) return entry.first;
  return std::nullopt;
}

std::string YamlReader::listOf(const std::set<std::string>& keys) {
  std::string list;
  for (const auto& key : keys) list += (list.empty() ? "" : ", ") + key;
  return list;
}

YAML::Node YamlReader::required(const YAML::Node& map, const std::string& key,
                                const std::string& what) const {
  const YAML::Node value = map[key];
  if (!value) fail(map, what + ": missing required key '" + key + "'");
  return value;
}

template <typename T>
T YamlReader::scalar(const YAML::Node& node, const std::string& what, const char* must_be) const {
  try {
    if (node.IsScalar()) return node.as<T>();
  } catch (const YAML::Exception&) {
  }
  fail(node, what + " must be " + must_be);
}

double YamlReader::number(const YAML::Node& node, const std::string& what) const {
  const double value = scalar<double>(node, what, "a number");
  if (!std::isfinite(value)) fail(node, what + " must be finite (got " + node.Scalar() + ")");
  return value;
}

double YamlReader::positive(const YAML::Node& node, const std::string& what) const {
  const double value = number(node, what);
  if (value <= 0.0) fail(node, what + " must be positive (got " + node.Scalar() + ")");
  return value;
}

std::vector<double> YamlReader::numbers(const YAML::Node& node, const std::string& what,
                                        int count) const {
  if (!node.IsSequence()) fail(node, what + " must be a list of numbers");
  if (count >= 0 && static_cast<int>(node.size()) != count)
    fail(node, what + " must have " + std::to_string(count) + " numbers (got " +
                   std::to_string(node.size()) + ")");
  std::vector<double> values;
  for (const auto& item : node) values.push_back(number(item, what));
  return values;
}

int YamlReader::integer(const YAML::Node& node, const std::string& what) const {
  return scalar<int>(node, what, "an integer");
}

bool YamlReader::flag(const YAML::Node& node, const std::string& what) const {
  return scalar<bool>(node, what, "true or false");
}

std::string YamlReader::string(const YAML::Node& node, const std::string& what) const {
  return scalar<std::string>(node, what, "a string");
}

std::string YamlReader::text(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar() || node.Scalar().empty()) fail(node, what + " must be a non-empty string");
  return node.Scalar();
}

std::string YamlReader::resolvePath(const std::string& path) const {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (std::filesystem::absolute(std::filesystem::path(file_).parent_path()) / p)
      .lexically_normal()
      .string();
}

// The public entry points, kept for plugins and apps that read YAML of their own.

YAML::Node loadYamlFile(const std::string& path) { return YamlReader(path).load(); }

YAML::Node loadYamlText(const std::string& text, const std::string& source) {
  return YamlReader(source).parse(text);
}

std::string where(const std::string& file, const YAML::Node& node) {
  return YamlReader(file).where(node);
}

void failAt(const std::string& file, const YAML::Node& node, const std::string& what) {
  YamlReader(file).fail(node, what);
}

}  // namespace manip
