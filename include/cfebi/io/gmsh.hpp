#pragma once
/// \file
/// gmsh MSH 4.1 ASCII reader for hexahedral meshes: Mesh<Hex8> (gmsh type 5), Mesh<Hex20>
/// (type 17) or Mesh<Hex27> (type 12), with boundary faces tagged from physical groups.
///
/// Every volume element of the matching type becomes an element (node order is gmsh's, which
/// the elements follow); any other volume element type is an error. Surface elements (Quad4 /
/// Quad8 / Quad9, gmsh types 3 / 16 / 10) that belong to a physical surface become boundary faces:
/// each is matched to the element face with the same vertices, so its own orientation does not
/// matter. The physical group's name gives the tag (docs/mesh.md):
///
///   body:<b>                                   body surface of body b
///   free_surface[:<box>]                       free surface of box (default 0)
///   box:<box>:x_min | x_max | y_min | y_max | bottom   a submerged face of a box (part of S_J)
///   seabed[:<box>]                             seabed inside box
///   symmetry_x[:<box>], symmetry_y[:<box>]     the plane x = 0 / y = 0
///   other[:<n>]                                anything else the caller wants to keep
///
/// Names are case-sensitive; any other name is an error naming the group. Surface elements of
/// entities without a physical group are ignored, and so are points and curves. Nodes not used by
/// a volume element are dropped; the rest keep the file's order.

#include <cfebi/core/error.hpp>
#include <cfebi/mesh/mesh.hpp>

#include <algorithm>
#include <array>
#include <fstream>
#include <istream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace cfebi::io {

/// The tag a physical-group name stands for (see the file comment); throws on an unknown name.
inline mesh::BoundaryTag tag_from_physical_name(const std::string& name)
{
  using mesh::BoundaryKind;
  using mesh::BoxFace;
  std::vector<std::string> parts;
  {
    std::stringstream ss(name);
    std::string p;
    while (std::getline(ss, p, ':')) parts.push_back(p);
  }
  auto number = [&](const std::string& s) {
    std::size_t used = 0;
    int v = -1;
    try {
      v = std::stoi(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    CFEBI_REQUIRE(used == s.size() && used > 0 && v >= 0, "physical group '" << name << "': '" << s
                                                                              << "' is not a non-negative id");
    return v;
  };
  CFEBI_REQUIRE(!parts.empty(), "empty physical group name");
  const std::string& k = parts[0];
  auto optional_id = [&]() {
    CFEBI_REQUIRE(parts.size() <= 2, "physical group '" << name << "' has too many fields");
    return parts.size() == 2 ? number(parts[1]) : 0;
  };
  if (k == "body") {
    CFEBI_REQUIRE(parts.size() == 2, "physical group '" << name << "' must be body:<id>");
    return {BoundaryKind::body, number(parts[1]), BoxFace::none};
  }
  if (k == "free_surface") return {BoundaryKind::free_surface, optional_id(), BoxFace::none};
  if (k == "seabed") return {BoundaryKind::seabed, optional_id(), BoxFace::none};
  if (k == "symmetry_x") return {BoundaryKind::symmetry_x, optional_id(), BoxFace::none};
  if (k == "symmetry_y") return {BoundaryKind::symmetry_y, optional_id(), BoxFace::none};
  if (k == "other") return {BoundaryKind::other, optional_id(), BoxFace::none};
  if (k == "box") {
    CFEBI_REQUIRE(parts.size() == 3, "physical group '" << name << "' must be box:<id>:<face>");
    const int id = number(parts[1]);
    constexpr std::array<const char*, 5> faces{"x_min", "x_max", "y_min", "y_max", "bottom"};
    for (std::size_t f = 0; f < faces.size(); ++f)
      if (parts[2] == faces[f]) return {BoundaryKind::box_face, id, static_cast<BoxFace>(f)};
    CFEBI_REQUIRE(false, "physical group '" << name << "': box face '" << parts[2]
                                            << "' is not x_min, x_max, y_min, y_max or bottom");
  }
  CFEBI_REQUIRE(false, "physical group '" << name << "' is not a cfebi tag (body:<b>, free_surface, box:<b>:<face>, "
                                                     "seabed, symmetry_x, symmetry_y, other)");
  return {};
}

namespace detail {

constexpr int gmsh_hex_type(int n_nodes) { return n_nodes == 8 ? 5 : n_nodes == 20 ? 17 : n_nodes == 27 ? 12 : -1; }
constexpr int gmsh_quad_type(int n_nodes) { return n_nodes == 4 ? 3 : n_nodes == 8 ? 16 : n_nodes == 9 ? 10 : -1; }
/// Nodes per element of the gmsh types a hexahedral mesh file may contain (0 = unknown).
inline int gmsh_nodes_of_type(int type)
{
  switch (type) {
    case 1: return 2;    // line
    case 8: return 3;    // line3
    case 15: return 1;   // point
    case 3: return 4;    // quad4
    case 16: return 8;   // quad8
    case 10: return 9;   // quad9
    case 2: return 3;    // triangle
    case 9: return 6;    // triangle6
    case 5: return 8;    // hex8
    case 17: return 20;  // hex20
    case 12: return 27;  // hex27
    case 4: return 4;    // tet4
    case 11: return 10;  // tet10
    case 6: return 6;    // prism6
    case 7: return 5;    // pyramid5
    default: return 0;
  }
}

/// Reads whitespace-separated tokens, tracking the section for error messages.
class Tokens {
 public:
  explicit Tokens(std::istream& in) : in_(in) {}
  template <class T>
  T next(const char* what)
  {
    T v{};
    in_ >> v;
    CFEBI_REQUIRE(!in_.fail(), "MSH file: could not read " << what << " in section " << section);
    return v;
  }
  /// The rest of the current line (for quoted names).
  std::string rest_of_line()
  {
    std::string s;
    std::getline(in_, s);
    return s;
  }
  /// Skips to the line "$End<name>".
  void skip_section(const std::string& name)
  {
    std::string s;
    while (in_ >> s)
      if (s == "$End" + name) return;
    CFEBI_REQUIRE(false, "MSH file: section $" << name << " is not closed");
  }
  bool word(std::string& s) { return static_cast<bool>(in_ >> s); }
  std::string section;

 private:
  std::istream& in_;
};

}  // namespace detail

/// Reads a gmsh MSH 4.1 ASCII mesh from `in` (see the file comment).
template <class E>
mesh::Mesh<E> read_gmsh(std::istream& in)
{
  using F = typename E::FaceElement;
  constexpr int hex_type = detail::gmsh_hex_type(E::n_nodes);
  constexpr int quad_type = detail::gmsh_quad_type(F::n_nodes);
  static_assert(hex_type > 0 && quad_type > 0, "read_gmsh: Hex8, Hex20 or Hex27 only");
  detail::Tokens tok(in);
  std::map<int, std::string> physical_names;              // surface physical tag → name
  std::map<int, std::vector<int>> surface_physicals;      // surface entity → physical tags
  std::map<long long, mesh::Point3> node_xyz;             // gmsh node tag → coordinates
  std::vector<std::array<long long, E::n_nodes>> volumes; // node tags
  struct Quad {
    long long tag;
    int entity;
    std::array<long long, F::n_nodes> nodes;
  };
  std::vector<Quad> quads;
  bool have_format = false;
  std::string w;
  while (tok.word(w)) {
    if (w.size() < 2 || w[0] != '$') CFEBI_REQUIRE(false, "MSH file: expected a section, found '" << w << "'");
    const std::string name = w.substr(1);
    tok.section = name;
    if (name == "MeshFormat") {
      const auto version = tok.next<std::string>("the version");
      const int file_type = tok.next<int>("the file type");
      tok.next<int>("the data size");
      CFEBI_REQUIRE(version.rfind("4.1", 0) == 0, "MSH file version " << version << " is not 4.1");
      CFEBI_REQUIRE(file_type == 0, "MSH file is binary; only ASCII is read");
      have_format = true;
      tok.skip_section(name);
    } else if (name == "PhysicalNames") {
      const int n = tok.next<int>("the number of physical names");
      for (int i = 0; i < n; ++i) {
        const int dim = tok.next<int>("a physical dimension");
        const int tag = tok.next<int>("a physical tag");
        std::string s = tok.rest_of_line();
        const auto a = s.find('"'), b = s.rfind('"');
        CFEBI_REQUIRE(a != std::string::npos && b > a, "MSH file: physical name of tag " << tag << " is not quoted");
        if (dim == 2) physical_names[tag] = s.substr(a + 1, b - a - 1);
      }
      tok.skip_section(name);
    } else if (name == "Entities") {
      const auto n_points = tok.next<std::size_t>("the number of points");
      const auto n_curves = tok.next<std::size_t>("the number of curves");
      const auto n_surfaces = tok.next<std::size_t>("the number of surfaces");
      const auto n_volumes = tok.next<std::size_t>("the number of volumes");
      for (std::size_t i = 0; i < n_points; ++i) {
        tok.next<int>("a point tag");
        for (int k = 0; k < 3; ++k) tok.next<double>("a point coordinate");
        const auto np = tok.next<std::size_t>("a physical tag count");
        for (std::size_t k = 0; k < np; ++k) tok.next<int>("a physical tag");
      }
      auto entity = [&](int dim, std::size_t count) {
        for (std::size_t i = 0; i < count; ++i) {
          const int tag = tok.next<int>("an entity tag");
          for (int k = 0; k < 6; ++k) tok.next<double>("a bounding box");
          const auto np = tok.next<std::size_t>("a physical tag count");
          for (std::size_t k = 0; k < np; ++k) {
            const int p = tok.next<int>("a physical tag");
            if (dim == 2) surface_physicals[tag].push_back(std::abs(p));
          }
          const auto nb = tok.next<std::size_t>("a bounding entity count");
          for (std::size_t k = 0; k < nb; ++k) tok.next<int>("a bounding entity");
        }
      };
      entity(1, n_curves);
      entity(2, n_surfaces);
      entity(3, n_volumes);
      tok.skip_section(name);
    } else if (name == "Nodes") {
      const auto n_blocks = tok.next<std::size_t>("the number of node blocks");
      tok.next<std::size_t>("the number of nodes");
      tok.next<long long>("the minimum node tag");
      tok.next<long long>("the maximum node tag");
      for (std::size_t b = 0; b < n_blocks; ++b) {
        const int dim = tok.next<int>("an entity dimension");
        tok.next<int>("an entity tag");
        const int parametric = tok.next<int>("the parametric flag");
        const auto n = tok.next<std::size_t>("a node count");
        // grown as tags are read, never sized by the count the file announces
        std::vector<long long> tags;
        for (std::size_t i = 0; i < n; ++i) tags.push_back(tok.next<long long>("a node tag"));
        for (long long t : tags) {
          mesh::Point3 x{tok.next<double>("x"), tok.next<double>("y"), tok.next<double>("z")};
          if (parametric)
            for (int k = 0; k < dim; ++k) tok.next<double>("a parametric coordinate");
          CFEBI_REQUIRE(node_xyz.emplace(t, x).second, "MSH file: node tag " << t << " appears twice");
        }
      }
      tok.skip_section(name);
    } else if (name == "Elements") {
      const auto n_blocks = tok.next<std::size_t>("the number of element blocks");
      tok.next<std::size_t>("the number of elements");
      tok.next<long long>("the minimum element tag");
      tok.next<long long>("the maximum element tag");
      for (std::size_t b = 0; b < n_blocks; ++b) {
        const int dim = tok.next<int>("an entity dimension");
        const int entity = tok.next<int>("an entity tag");
        const int type = tok.next<int>("an element type");
        const auto n = tok.next<std::size_t>("an element count");
        const int nn = detail::gmsh_nodes_of_type(type);
        CFEBI_REQUIRE(nn > 0, "MSH file: element type " << type << " is not supported");
        CFEBI_REQUIRE(dim != 3 || type == hex_type, "MSH file: volume element type " << type << " cannot be read into a mesh of "
                                                                                     << E::n_nodes << "-node hexahedra (gmsh type "
                                                                                     << hex_type << ")");
        for (std::size_t i = 0; i < n; ++i) {
          const long long tag = tok.next<long long>("an element tag");
          if (dim == 3) {
            std::array<long long, E::n_nodes> el{};
            for (auto& t : el) t = tok.next<long long>("an element node");
            volumes.push_back(el);
          } else if (dim == 2 && type == quad_type) {
            Quad q{tag, entity, {}};
            for (auto& t : q.nodes) t = tok.next<long long>("an element node");
            quads.push_back(q);
          } else {
            CFEBI_REQUIRE(dim != 2 || surface_physicals.count(entity) == 0 || surface_physicals[entity].empty(),
                          "MSH file: surface element " << tag << " of type " << type << " in a physical surface does not match "
                                                       << F::n_nodes << "-node quadrilateral faces (gmsh type " << quad_type << ")");
            for (int k = 0; k < nn; ++k) tok.next<long long>("an element node");
          }
        }
      }
      tok.skip_section(name);
    } else {
      tok.skip_section(name);  // $Periodic, $NodeData, … are not needed
    }
  }
  CFEBI_REQUIRE(have_format, "MSH file has no $MeshFormat section");
  CFEBI_REQUIRE(!volumes.empty(), "MSH file has no " << E::n_nodes << "-node hexahedra");

  mesh::Mesh<E> m;
  std::map<long long, int> index;
  for (const auto& el : volumes) {
    std::array<int, E::n_nodes> e{};
    for (int a = 0; a < E::n_nodes; ++a) {
      const long long t = el[static_cast<std::size_t>(a)];
      auto it = index.find(t);
      if (it == index.end()) {
        const auto x = node_xyz.find(t);
        CFEBI_REQUIRE(x != node_xyz.end(), "MSH file: element node tag " << t << " is not in $Nodes");
        it = index.emplace(t, m.n_nodes()).first;
        m.nodes.push_back(x->second);
      }
      e[static_cast<std::size_t>(a)] = it->second;
    }
    m.elements.push_back(e);
  }
  // element faces by their sorted vertex nodes
  std::map<std::array<int, 4>, std::pair<int, int>> faces;
  for (int e = 0; e < m.n_elements(); ++e)
    for (int f = 0; f < E::n_faces; ++f) {
      std::array<int, 4> key{};
      for (int a = 0; a < 4; ++a) key[static_cast<std::size_t>(a)] = m.elements[static_cast<std::size_t>(e)][E::faces[f][a]];
      std::sort(key.begin(), key.end());
      faces.emplace(key, std::pair{e, f});
    }
  for (const auto& q : quads) {
    const auto ph = surface_physicals.find(q.entity);
    if (ph == surface_physicals.end() || ph->second.empty()) continue;
    CFEBI_REQUIRE(ph->second.size() == 1, "MSH file: surface " << q.entity << " belongs to " << ph->second.size()
                                                                << " physical groups; a face takes one tag");
    const auto nm = physical_names.find(ph->second[0]);
    CFEBI_REQUIRE(nm != physical_names.end(), "MSH file: physical surface " << ph->second[0] << " has no name");
    const mesh::BoundaryTag tag = tag_from_physical_name(nm->second);
    std::array<int, 4> key{};
    for (int a = 0; a < 4; ++a) {
      const auto it = index.find(q.nodes[static_cast<std::size_t>(a)]);
      CFEBI_REQUIRE(it != index.end(), "MSH file: surface element " << q.tag << " ('" << nm->second
                                                                    << "') uses a node of no hexahedron");
      key[static_cast<std::size_t>(a)] = it->second;
    }
    std::sort(key.begin(), key.end());
    const auto f = faces.find(key);
    CFEBI_REQUIRE(f != faces.end(), "MSH file: surface element " << q.tag << " ('" << nm->second
                                                                 << "') is not a face of any hexahedron");
    m.boundary_faces.push_back({f->second.first, f->second.second, tag});
  }
  return m;
}

/// Reads a gmsh MSH 4.1 ASCII file.
template <class E>
mesh::Mesh<E> read_gmsh(const std::string& path)
{
  std::ifstream file(path);
  CFEBI_REQUIRE(file, "cannot open '" << path << "'");
  return read_gmsh<E>(file);
}

}  // namespace cfebi::io
