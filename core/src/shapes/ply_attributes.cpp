#include "shapes/ply_attributes.h"

#include <cctype>
#include <map>

namespace spectra {

namespace {

// "color_2" → ("color", 2); false when the name has no `_<digits>` suffix.
bool split_channel(const std::string& name, std::string& base, int& channel) {
  const size_t underscore = name.rfind('_');
  if (underscore == std::string::npos || underscore == 0 || underscore + 1 == name.size()) return false;
  const std::string digits = name.substr(underscore + 1);
  if (digits.size() > 6) return false;
  for (char c : digits)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  base = name.substr(0, underscore);
  channel = std::stoi(digits);
  return true;
}

}  // namespace

PlyAttributeSink::PlyAttributeSink(const std::string& element, const std::vector<std::string>& names,
                                   const std::vector<bool>& usable)
    : slot_(names.size()) {
  // base name → (channel → property index)
  std::map<std::string, std::map<int, size_t>> groups;
  std::vector<size_t> alone;
  for (size_t j = 0; j < names.size(); ++j) {
    if (!usable[j]) continue;
    std::string base;
    int channel = 0;
    if (split_channel(names[j], base, channel) && groups[base].emplace(channel, j).second) continue;
    alone.push_back(j);
  }
  const bool per_face = element == "face";
  const auto add = [&](const std::string& name, const std::vector<size_t>& properties) {
    MeshAttribute a;
    a.name = element + "_" + name;
    a.channels = int(properties.size());
    a.per_face = per_face;
    for (size_t c = 0; c < properties.size(); ++c) slot_[properties[c]] = {int(attributes_.size()), int(c)};
    attributes_.push_back(std::move(a));
  };
  for (const auto& [base, channels] : groups) {
    // Channels 0 … n − 1 make one attribute; any other numbering leaves each property alone.
    bool contiguous = channels.begin()->first == 0 && channels.rbegin()->first == int(channels.size()) - 1;
    if (contiguous) {
      std::vector<size_t> properties;
      for (const auto& [c, j] : channels) properties.push_back(j);
      add(base, properties);
    } else {
      for (const auto& [c, j] : channels) add(names[j], {j});
    }
  }
  for (size_t j : alone) add(names[j], {j});
  pending_offset_.resize(attributes_.size());
  size_t offset = 0;
  for (size_t a = 0; a < attributes_.size(); ++a) {
    pending_offset_[a] = offset;
    offset += size_t(attributes_[a].channels);
  }
  pending_.assign(offset, 0.0f);
}

void PlyAttributeSink::reserve_records(size_t records) {
  for (MeshAttribute& a : attributes_) a.values.assign(records * size_t(a.channels), 0.0f);
}

void PlyAttributeSink::set(size_t record, size_t j, float value) {
  const Slot s = slot_[j];
  MeshAttribute& a = attributes_[size_t(s.attribute)];
  a.values[record * size_t(a.channels) + size_t(s.channel)] = value;
}

void PlyAttributeSink::set_pending(size_t j, float value) {
  const Slot s = slot_[j];
  pending_[pending_offset_[size_t(s.attribute)] + size_t(s.channel)] = value;
}

void PlyAttributeSink::commit_face(size_t triangles) {
  for (size_t a = 0; a < attributes_.size(); ++a) {
    MeshAttribute& attr = attributes_[a];
    const float* v = &pending_[pending_offset_[a]];
    for (size_t t = 0; t < triangles; ++t) attr.values.insert(attr.values.end(), v, v + attr.channels);
  }
  std::fill(pending_.begin(), pending_.end(), 0.0f);
}

void PlyAttributeSink::move_into(std::vector<MeshAttribute>& out) {
  for (MeshAttribute& a : attributes_) out.push_back(std::move(a));
  attributes_.clear();
}

}  // namespace spectra
