#include "config/yaml_read_archive.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace tov {

namespace {

std::string unitText(const KeySpec& s) { return *s.unit ? std::string(" (") + s.unit + ")" : std::string(); }

bool inRange(double v, const KeySpec& s) { return (s.lo_open ? v > s.lo : v >= s.lo) && v <= s.hi; }

}  // namespace

YamlReadArchive::YamlReadArchive(const std::string& file, std::vector<std::string>& files,
                                 const std::vector<YamlLayer>& overrides)
    : YamlReadArchive(open(file, files, nullptr, overrides)) {}

YamlReadArchive::YamlReadArchive(std::vector<YamlLayer> layers, std::string where, std::shared_ptr<Shared> shared)
    : layers_(std::move(layers)), where_(std::move(where)), shared_(std::move(shared)) {}

YamlReadArchive YamlReadArchive::open(const std::string& file, std::vector<std::string>& files,
                                      std::shared_ptr<Shared> shared, std::vector<YamlLayer> overrides) {
  std::vector<YamlLayer> chain = std::move(overrides);  // over the file and its bases
  for (YamlLayer& layer : loadYamlChain(file)) {
    files.push_back(layer.file);
    chain.push_back(std::move(layer));
  }
  // The first file opened is the root, whose sections KeySpec::extends names.
  if (!shared) shared = std::make_shared<Shared>(Shared{&files, chain});
  YamlReadArchive archive(std::move(chain), "", std::move(shared));
  archive.used_.insert("base");  // read by loadYamlChain
  return archive;
}

std::string YamlReadArchive::qualified(const std::string& key) const {
  return where_.empty() ? key : where_ + "." + key;
}

void YamlReadArchive::fail(const std::string& key, const std::string& message) const {
  const std::optional<Found> f = lookup(key);
  if (f) failAt(*f->layer, f->node, "'" + f->what + "': " + message);
  failAt(layers_.front(), layers_.front().node, "'" + qualified(key) + "': " + message);
}

void YamlReadArchive::failAtValue(const Found& f, const YAML::Node& n, const std::string& message) const {
  failAt(*f.layer, n, "'" + f.what + "'" + message);
}

std::optional<YamlReadArchive::Found> YamlReadArchive::lookup(const std::string& key) const {
  for (const YamlLayer& layer : layers_) {
    const YAML::Node n = layer.node[key];
    if (n) return Found{n, &layer, qualified(key)};
  }
  return std::nullopt;
}

std::optional<YamlReadArchive::Found> YamlReadArchive::find(const std::string& key, const KeySpec& spec) {
  used_.insert(key);
  std::optional<Found> f = lookup(key);
  if (!f && spec.is_required) failAt(layers_.front(), layers_.front().node, "missing key '" + qualified(key) + "'");
  return f;
}

std::optional<YamlReadArchive> YamlReadArchive::fileSection(const std::string& key, const KeySpec& spec) {
  used_.insert(key);
  // Overrides giving a mapping set keys inside the file; the first layer giving anything else names it.
  std::vector<YamlLayer> inner;
  std::optional<Found> f;
  for (const YamlLayer& layer : layers_) {
    const YAML::Node n = layer.node[key];
    if (!n) continue;
    if (!isOverride(layer) || !n.IsMap()) {
      f = Found{n, &layer, qualified(key)};
      break;
    }
    inner.emplace_back(n, layer.file, layer.via);
  }
  if (!f) {
    if (!inner.empty())
      failAt(inner.front(), inner.front().node, "'" + qualified(key) + "' names no file to set keys in");
    if (spec.is_required) failAt(layers_.front(), layers_.front().node, "missing key '" + qualified(key) + "'");
    return std::nullopt;
  }
  if (!f->node.IsScalar()) failAtValue(*f, f->node, " must be a file name");
  const std::string file = resolveAgainst(f->layer->file, f->node.Scalar());
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) failAtValue(*f, f->node, ": " + file + ": not a file");
  for (YamlLayer& layer : inner) checkMapping(layer, qualified(key));
  return open(file, *shared_->files, shared_, std::move(inner));
}

std::optional<YamlReadArchive> YamlReadArchive::section(const std::string& key, const KeySpec& spec) {
  if (spec.form == KeySpec::Form::kFile) return fileSection(key, spec);
  // The mapping in each layer that gives one, down to a layer whose value is no mapping (it
  // replaces whatever the bases below say); then the section it extends.
  const std::string where = qualified(key);
  std::vector<YamlLayer> merged;
  auto gather = [&merged](const std::vector<YamlLayer>& layers, const std::string& name, const std::string& what) {
    for (const YamlLayer& layer : layers) {
      const YAML::Node n = layer.node[name];
      if (!n) continue;
      const YamlLayer sub{n, layer.file, layer.via};
      if (!merged.empty() && !n.IsMap()) break;
      checkMapping(sub, what);
      merged.push_back(sub);
    }
  };
  if (find(key, spec)) gather(layers_, key, where);
  if (spec.extends_section) gather(shared_->root, spec.extends_section, spec.extends_section);
  if (merged.empty()) return std::nullopt;
  return YamlReadArchive(std::move(merged), where, shared_);
}

double YamlReadArchive::number(const Found& f, const YAML::Node& n, const KeySpec& spec) const {
  double value = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, value)) failAtValue(f, n, " must be a number");
  if (!std::isfinite(value)) failAtValue(f, n, " must be finite");
  if (!inRange(value, spec)) {
    std::ostringstream msg;
    msg << " = " << value << " is out of range " << rangeText(spec) << unitText(spec);
    failAtValue(f, n, msg.str());
  }
  return spec.convert ? spec.convert(value) : value;
}

std::vector<double> YamlReadArchive::numbers(const Found& f, const KeySpec& spec, int size) const {
  const YAML::Node& n = f.node;
  if (spec.form == KeySpec::Form::kPose && (!n.IsSequence() || n.size() != 7))
    failAtValue(f, n, " must be a pose [x, y, z, qw, qx, qy, qz]");
  if (!n.IsSequence()) failAtValue(f, n, " must be a list of numbers");
  if (size >= 0 && static_cast<int>(n.size()) != size)
    failAtValue(f, n, " must have " + std::to_string(size) + " numbers (got " + std::to_string(n.size()) + ")");
  if (spec.is_nonempty && n.size() == 0) failAtValue(f, n, " must not be empty");
  std::vector<double> out;
  for (const auto& item : n) out.push_back(number(f, item, spec));
  if (spec.form == KeySpec::Form::kPose) {
    const double norm = std::sqrt(out[3] * out[3] + out[4] * out[4] + out[5] * out[5] + out[6] * out[6]);
    if (std::abs(norm - 1.0) > 1e-6) {
      std::ostringstream msg;
      msg << ": quaternion [qw qx qy qz] must have unit norm (norm is " << norm << ")";
      failAtValue(f, n, msg.str());
    }
  }
  if (spec.form == KeySpec::Form::kDirection && std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]) < 1e-9)
    failAtValue(f, n, " must be a non-zero direction");
  return out;
}

void YamlReadArchive::copyNumbers(const Found& f, const KeySpec& spec, double* out, std::size_t size) const {
  const std::vector<double> v = numbers(f, spec, static_cast<int>(size));
  std::copy(v.begin(), v.end(), out);
}

void YamlReadArchive::Visit(const char* key, double& value, const KeySpec& spec) {
  if (const std::optional<Found> f = find(key, spec)) value = number(*f, f->node, spec);
}

void YamlReadArchive::Visit(const char* key, int& value, const KeySpec& spec) {
  const std::optional<Found> f = find(key, spec);
  if (!f) return;
  int v = 0;
  if (!f->node.IsScalar() || !YAML::convert<int>::decode(f->node, v)) failAtValue(*f, f->node, " must be an integer");
  if (!inRange(v, spec))
    failAtValue(*f, f->node, " = " + std::to_string(v) + " is out of range " + rangeText(spec) + unitText(spec));
  value = v;
}

void YamlReadArchive::Visit(const char* key, bool& value, const KeySpec& spec) {
  const std::optional<Found> f = find(key, spec);
  if (f && (!f->node.IsScalar() || !YAML::convert<bool>::decode(f->node, value)))
    failAtValue(*f, f->node, " must be true or false");
}

void YamlReadArchive::Visit(const char* key, std::string& value, const KeySpec& spec) {
  const std::optional<Found> f = find(key, spec);
  if (!f) return;
  if (!f->node.IsScalar()) failAtValue(*f, f->node, " must be a string");
  value = spec.form == KeySpec::Form::kFile ? resolveAgainst(f->layer->file, f->node.Scalar()) : f->node.Scalar();
}

void YamlReadArchive::Visit(const char* key, std::vector<double>& value, const KeySpec& spec) {
  if (const std::optional<Found> f = find(key, spec)) value = numbers(*f, spec, -1);
}

void YamlReadArchive::Visit(const char* key, Vec3& value, const KeySpec& spec) {
  if (const std::optional<Found> f = find(key, spec)) copyNumbers(*f, spec, value.data(), 3);
}

void YamlReadArchive::Visit(const char* key, std::optional<Pose7>& value, const KeySpec& spec) {
  if (const std::optional<Found> f = find(key, spec)) copyNumbers(*f, spec, value.emplace().data(), 7);
}

void YamlReadArchive::Visit(const char* key, std::vector<Pose7>& value, const KeySpec& spec) {
  const std::optional<Found> f = find(key, spec);
  if (!f) return;
  if (!f->node.IsSequence() || f->node.size() == 0) failAtValue(*f, f->node, " must be a list of poses");
  value.clear();
  for (const auto& item : f->node) copyNumbers(Found{item, f->layer, f->what}, spec, value.emplace_back().data(), 7);
}

std::size_t YamlReadArchive::choose(const Found& f, const std::vector<const char*>& names) const {
  if (!f.node.IsScalar()) failAtValue(f, f.node, " must be a string");
  const std::string& got = f.node.Scalar();
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (got == names[i]) return i;
    list += (i ? ", " : "") + std::string(names[i]);
  }
  failAtValue(f, f.node, " must be one of " + list + " (got '" + got + "')");
}

std::vector<std::size_t> YamlReadArchive::chooseEach(const Found& f, const KeySpec& spec,
                                                     const std::vector<const char*>& names) const {
  if (!f.node.IsSequence()) failAtValue(f, f.node, " must be a list of names");
  if (spec.is_nonempty && f.node.size() == 0) failAtValue(f, f.node, " must not be empty");
  std::vector<std::size_t> chosen;
  for (const auto& item : f.node) chosen.push_back(choose(Found{item, f.layer, f.what}, names));
  return chosen;
}

void YamlReadArchive::finish() const {
  for (const YamlLayer& layer : layers_)
    for (const auto& kv : layer.node) {  // plain keys only (checkMapping)
      if (!used_.count(kv.first.Scalar()))
        failAt(layer, kv.first, "unknown key '" + qualified(kv.first.Scalar()) + "'");
    }
}

}  // namespace tov
