// Small mesh files the robot tests write themselves: ascii/binary STL, OBJ and Collada.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

namespace sb::test {

// One triangle (0,0,0) (1,0,0) (0,1,0), in ascii STL.
inline std::string asciiStl() {
    return "solid tri\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
           "   vertex 0 1 0\n  endloop\n endfacet\nendsolid tri\n";
}

// `triangles` copies of the same triangle in binary STL. The header may start with "solid",
// as many CAD exporters write it, which must not make the file read as ascii.
inline std::string binaryStl(std::uint32_t triangles, const std::string& header = "binary") {
    std::string s(80, ' ');
    s.replace(0, header.size(), header);
    s.append(reinterpret_cast<const char*>(&triangles), 4);
    const float facet[12] = {0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 2, 0};
    for (std::uint32_t i = 0; i < triangles; ++i) {
        s.append(reinterpret_cast<const char*>(facet), sizeof facet);
        s.append(2, '\0');
    }
    return s;
}

inline std::string objTriangle() { return "v 0 0 0\nv 0.5 0 0\nv 0 0.5 0\nf 1 2 3\n"; }

// The triangle (0,0,0) (1,0,0) (0,1,0) as glTF 2.0 with its buffer embedded.
inline std::string gltfTriangle() {
    return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
  "buffers": [{"byteLength": 36,
    "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
  "bufferViews": [{"buffer": 0, "byteLength": 36}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
    "min": [0, 0, 0], "max": [1, 1, 0]}]})";
}

// A triangle reaching 100 units along the up axis, in a file whose unit is a centimetre.
inline std::string colladaTriangle(const std::string& upAxis, const std::string& positions) {
    return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="centimeter" meter="0.01"/><up_axis>)" +
           upAxis + R"(</up_axis></asset>
  <library_geometries>
    <geometry id="tri" name="tri"><mesh>
      <source id="tri-pos"><float_array id="tri-pos-array" count="9">)" +
           positions + R"(</float_array>
        <technique_common><accessor source="#tri-pos-array" count="3" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="tri-vtx"><input semantic="POSITION" source="#tri-pos"/></vertices>
      <triangles count="1"><input semantic="VERTEX" source="#tri-vtx" offset="0"/>
        <p>0 1 2</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="Scene">
    <node id="n" name="n"><instance_geometry url="#tri"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#Scene"/></scene>
</COLLADA>
)";
}

}  // namespace sb::test
