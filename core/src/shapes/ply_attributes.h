#pragma once
// The extra properties of a PLY element gathered into MeshAttributes (mesh.h), with Mitsuba 3's
// names: `<base>_0`, `<base>_1`, … of the vertex element become "vertex_<base>" with one channel
// each, in order (only when the indices run 0, 1, …, n − 1; otherwise each property stands alone
// under its own name), and any other unused scalar property "vertex_<name>" with one channel.
// Face properties likewise, "face_…", each value copied to every triangle of its polygon.
#include <cstdint>
#include <string>
#include <vector>

#include "spectra/shapes/mesh.h"

namespace spectra {

class PlyAttributeSink {
 public:
  // `names` are the element's properties in header order; `usable[j]` is false for those the mesh
  // reads itself (x, y, z, …) and for lists.
  PlyAttributeSink(const std::string& element, const std::vector<std::string>& names, const std::vector<bool>& usable);

  bool empty() const { return attributes_.empty(); }
  // The channels of all attributes together: floats stored per vertex (or per triangle).
  size_t floats_per_record() const { return pending_.size(); }
  // Whether property j feeds an attribute.
  bool wants(size_t j) const { return j < slot_.size() && slot_[j].attribute >= 0; }

  // Vertex elements: property j of record `record` (records arrive in order, from 0).
  void set(size_t record, size_t j, float value);
  // Face elements: property j of the current face, then the number of triangles that face made.
  void set_pending(size_t j, float value);
  void commit_face(size_t triangles);

  // Sizes every vertex attribute for `records` records (before set()).
  void reserve_records(size_t records);
  void move_into(std::vector<MeshAttribute>& out);

 private:
  struct Slot {
    int attribute = -1, channel = 0;
  };
  std::vector<MeshAttribute> attributes_;
  std::vector<Slot> slot_;
  std::vector<float> pending_;  // one face's values, attribute by attribute
  std::vector<size_t> pending_offset_;
};

}  // namespace spectra
