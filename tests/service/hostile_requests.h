#pragma once
// Cheap hostile requests, each a few hundred kilobytes that once cost the
// server gigabytes or many CPU seconds: an include diamond, many `$` uses, a PLY header of
// empty elements, a zlib bomb in a .serialized, and a PNG declaring 8192² texels. Shared by the
// in-process budget suite and the loopback fault test, which sends them repeatedly.
#include <grpcpp/support/status.h>
#include <zlib.h>

#include <cstdint>
#include <string>
#include <vector>

#include "spectra/v1/render.pb.h"

namespace spectra::service::test {

struct HostileRequest {
  const char* finding;  // what it is, for test messages
  v1::SubmitSweepRequest request;
  grpc::StatusCode expected;  // how the server must refuse it
  const char* names;          // a part of the refusal: the flag, or the reason
};

// A 16 × 16 scene with `body`.
inline std::string hostile_scene(const std::string& body) {
  return "<scene version=\"3.0.0\">\n<sensor type=\"perspective\"><film type=\"hdrfilm\">"
         "<integer name=\"width\" value=\"16\"/><integer name=\"height\" value=\"16\"/></film></sensor>\n" +
         body + "\n</scene>\n";
}

inline void add_asset(v1::SubmitSweepRequest& r, const std::string& name, const std::string& data) {
  v1::Asset* a = r.add_assets();
  a->set_name(name);
  a->set_data(data);
}

// Finding 1: d<k>.xml includes d<k+1>.xml twice, 2^(levels+1) - 2 expansions.
inline v1::SubmitSweepRequest include_diamond_request(int levels) {
  v1::SubmitSweepRequest r;
  r.set_scene_name("scene.xml");
  r.set_scene_xml(hostile_scene("<include filename=\"d1.xml\"/>\n<include filename=\"d1.xml\"/>"));
  for (int k = 1; k < levels; ++k) {
    const std::string inc = "<include filename=\"d" + std::to_string(k + 1) + ".xml\"/>\n";
    add_asset(r, "d" + std::to_string(k) + ".xml", "<scene version=\"3.0.0\">\n" + inc + inc + "</scene>\n");
  }
  add_asset(r, "d" + std::to_string(levels) + ".xml", "<scene version=\"3.0.0\">\n<shape type=\"sphere\"/>\n</scene>\n");
  return r;
}

// Finding 2: `uses` uses of $name in one value (0.7 MB for 20,000 uses took 8.7 s when
// substitution grew with uses × defaults); the value is then no number.
inline v1::SubmitSweepRequest many_substitutions_request(int uses) {
  std::string value;
  for (int i = 0; i < uses; ++i) value += "$radius_with_a_long_name ";
  v1::SubmitSweepRequest r;
  r.set_scene_name("scene.xml");
  std::string defaults;
  for (int i = 0; i < 200; ++i) defaults += "<default name=\"unused" + std::to_string(i) + "\" value=\"1\"/>\n";
  r.set_scene_xml(hostile_scene(defaults + "<default name=\"radius_with_a_long_name\" value=\"1\"/>\n"
                                "<shape type=\"sphere\"><float name=\"radius\" value=\"" + value + "\"/></shape>"));
  return r;
}

// Finding 2: a PLY header of `elements` empty elements (100,000 took 11.4 s).
inline v1::SubmitSweepRequest ply_header_request(int elements) {
  std::string ply = "ply\nformat ascii 1.0\n";
  for (int i = 0; i < elements; ++i) ply += "element e" + std::to_string(i) + " 0\n";
  v1::SubmitSweepRequest r;
  r.set_scene_name("scene.xml");
  r.set_scene_xml(hostile_scene("<shape type=\"ply\"><string name=\"filename\" value=\"h.ply\"/></shape>"));
  add_asset(r, "h.ply", ply + "end_header\n");
  return r;
}

// Finding 3: a .serialized shape (version 4, single precision, positions only) declaring
// `count` vertices and `count` triangles, all zeros (24 bytes each pair), which deflate 1000:1.
inline std::string serialized_bomb(uint64_t count) {
  std::string raw = {0x00, 0x10, 0x00, 0x00, 's', 0};  // flags 0x1000, name "s"
  for (uint64_t v : {count, count})
    for (int k = 0; k < 8; ++k) raw.push_back(char(uint8_t(v >> (8 * k))));
  raw.resize(raw.size() + count * 24, 0);
  uLongf size = compressBound(uLong(raw.size()));
  std::string packed(size, '\0');
  compress2(reinterpret_cast<Bytef*>(packed.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
            uLong(raw.size()), 9);
  return std::string("\x1c\x04\x04\x00", 4) + packed.substr(0, size);
}

inline v1::SubmitSweepRequest zlib_bomb_request(uint64_t count) {
  v1::SubmitSweepRequest r;
  r.set_scene_name("scene.xml");
  r.set_scene_xml(hostile_scene("<shape type=\"serialized\"><string name=\"filename\" value=\"bomb.serialized\"/></shape>"));
  add_asset(r, "bomb.serialized", serialized_bomb(count));
  return r;
}

// A PNG whose header declares `side`² RGB texels, with next to no data (the
// 196 KB file of 8192² once took 1.83 GB).
inline std::string png_declaring(uint32_t side) {
  const auto be32 = [](std::string& out, uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) out.push_back(char(uint8_t(v >> s)));
  };
  const auto chunk = [&](std::string& out, const std::string& type, const std::string& data) {
    be32(out, uint32_t(data.size()));
    const std::string body = type + data;
    out += body;
    be32(out, uint32_t(crc32(0, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size()))));
  };
  std::string png = "\x89PNG\r\n\x1a\n", ihdr;
  be32(ihdr, side);
  be32(ihdr, side);
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", std::string("\x78\x01\x00\x00\x00", 5));
  chunk(png, "IEND", "");
  return png;
}

inline v1::SubmitSweepRequest huge_png_request(uint32_t side) {
  v1::SubmitSweepRequest r;
  r.set_scene_name("scene.xml");
  r.set_scene_xml(hostile_scene("<shape type=\"sphere\"><bsdf type=\"diffuse\"><texture type=\"bitmap\" "
                                "name=\"reflectance\"><string name=\"filename\" value=\"huge.png\"/>"
                                "</texture></bsdf></shape>"));
  add_asset(r, "huge.png", png_declaring(side));
  return r;
}

// The five, sized as they were first found, and how a server with the default limits but a job
// memory budget (--max-job-memory-bytes) below 192 MiB refuses each. The bomb declares 8 Mi
// vertices and triangles: 192 MiB inflated, within --max-mesh-bytes, so only the job's budget
// stops it.
inline std::vector<HostileRequest> hostile_requests() {
  return {
      {"include diamond of 2^17 expansions", include_diamond_request(16), grpc::StatusCode::RESOURCE_EXHAUSTED,
       "--max-included-files"},
      {"20,000 $ uses", many_substitutions_request(20000), grpc::StatusCode::INVALID_ARGUMENT, "radius"},
      {"PLY header of 100,000 elements", ply_header_request(100000), grpc::StatusCode::RESOURCE_EXHAUSTED,
       "--max-ply-elements"},
      {"zlib bomb of 192 MiB", zlib_bomb_request(uint64_t(8) << 20), grpc::StatusCode::RESOURCE_EXHAUSTED,
       "--max-job-memory-bytes"},
      {"PNG of 8192²", huge_png_request(8192), grpc::StatusCode::RESOURCE_EXHAUSTED, "--max-image-texels"},
  };
}

}  // namespace spectra::service::test
