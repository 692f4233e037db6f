#pragma once
// InputLimits: what loading one scene may cost, checked from sizes the input declares before
// the memory is allocated or the time spent. A small hostile file can otherwise expand to
// gigabytes: an include diamond (file k includes file k+1 twice) doubles per level, a 200 KB
// PNG declares 8192² texels, a zlib stream inflates 1000:1. Each limit is a parameter of
// load_scene_description(), carried in the SceneDescription (and every SceneNode) to
// build_scene(), which reads the meshes and images; a render server can lower them per request.
// A refusal is a SceneError naming the file, the limit's field name and its value.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

namespace spectra {

struct InputLimits {
  // XML text of the main file plus every <include> expansion (a file included twice counts
  // twice): the size of the document the loader actually parses.
  uint64_t max_xml_bytes = uint64_t(64) << 20;
  // <include> elements expanded, in the whole scene.
  uint32_t max_included_files = 4096;
  // Size of one mesh or image file, checked before it is read.
  uint64_t max_file_bytes = uint64_t(2) << 30;
  // Bytes one mesh's declared vertex and index arrays take once decoded (.serialized and PLY
  // counts), checked before decompressing or allocating: 512 MiB holds over 10 million triangles.
  uint64_t max_mesh_bytes = uint64_t(512) << 20;
  // Texels one bitmap texture or environment map declares (width × height), checked before
  // decoding: 2^25 is 8192 × 4096; 8192² from a 196 KB PNG took 1.8 GB.
  int64_t max_image_texels = int64_t(1) << 25;
  // `element` and `property` lines of one PLY header (real files have two to four elements and
  // a dozen properties); without this bound a header of 100,000 empty elements took seconds.
  uint32_t max_ply_elements = 256;
  uint32_t max_ply_properties = 4096;
  // Bytes the scene's loaded data may take together: every mesh's arrays, every image's texels
  // and the film's pixel buffers, each claimed from its declared size before it is allocated
  // (claim_scene_bytes). The limits above bound one file; this bounds their sum, so that ten
  // meshes just under max_mesh_bytes cannot add up to more than a render server can hold.
  uint64_t max_scene_bytes = UINT64_MAX;
  // The running total claimed against max_scene_bytes while one SceneDescription is built:
  // made by the loader and shared by every copy of these limits it gives the scene's nodes,
  // since the plugins that allocate only see their own node. Null: claims are not summed.
  std::shared_ptr<std::atomic<uint64_t>> scene_bytes_claimed;
};

// Adds `bytes` (of `what`, e.g. "the mesh's vertex and index arrays") to the scene's total and
// returns "" when it stays within max_scene_bytes, else the reason naming max_scene_bytes (the
// claim is then not counted). Thread-safe.
std::string claim_scene_bytes(const InputLimits& limits, uint64_t bytes, const std::string& what);

}  // namespace spectra
