// 03-meshes — the canonical bodies in their boxes, meshed with quadratic hexahedra.
//
// Run:   ./03-meshes                 table for levels 1-3, writes 03-<shape>.vtu (level 1)
//        ./03-meshes --csv           the same table as CSV
//        ./03-meshes --levels 4 --hex27 --output /tmp --no-vtu
//        ./03-meshes --interpolate   Hex20 faces with every node on the sphere (the old fit)
//
// What:  for each canonical shape (a body inside its own rectangular box), the mesh
//        size (nodes, elements, S_J nodes), the worst scaled Jacobian at the element nodes,
//        the submerged volume and the waterplane area from the wetted body faces (divergence
//        theorem) beside their exact values, and the largest front of the frontal solver's
//        element ordering.
// New idea: the geometry is part of the discretisation. Quadratic faces put the body's nodes on
//        the exact surface, and the volume error falls like h⁴ (docs/validation.md); on the
//        sphere, Hex20's Quad8 faces keep the surface's mean only if their mid-edge nodes move
//        off it by O(h⁴) (the default mean-preserving fit; --interpolate shows the difference).
//
// Sections: 1. options; 2. the shapes; 3. one row per shape and level; 4. the check.

#include <cfebi/element/hex20.hpp>
#include <cfebi/element/hex27.hpp>
#include <cfebi/hydro/hydrostatics.hpp>
#include <cfebi/io/vtk.hpp>
#include <cfebi/mesh/quality.hpp>
#include <cfebi/mesh/shapes.hpp>
#include <cfebi/solver/element_ordering.hpp>
#include <cfebi/solver/element_topology.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iostream>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace cfebi::mesh;

// 1. Options -------------------------------------------------------------------------------
struct Options {
  bool csv = false, vtu = true, hex27 = false;
  SurfaceFit fit = SurfaceFit::mean_preserving;  // Hex20 on the sphere (docs/mesh.md)
  int levels = 3;
  std::string output = ".";
};

Options parse(int argc, char** argv)
{
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--csv") o.csv = true;
    else if (a == "--no-vtu") o.vtu = false;
    else if (a == "--hex27") o.hex27 = true;
    else if (a == "--interpolate") o.fit = SurfaceFit::interpolate;
    else if (a == "--levels" && i + 1 < argc) o.levels = std::stoi(argv[++i]);
    else if (a == "--output" && i + 1 < argc) o.output = argv[++i];
    else {
      std::cerr << "usage: 03-meshes [--csv] [--no-vtu] [--hex27] [--interpolate] [--levels N] [--output DIR]\n";
      std::exit(2);
    }
  }
  if (o.levels < 1) o.levels = 1;
  return o;
}

// 2. The shapes -----------------------------------------------------------------------------
// Each returns the meshed bodies (one box each) at a level; exact values come with them.
template <class E>
std::vector<BodyMesh<E>> shape(const std::string& name, int level, SurfaceFit fit)
{
  ShapeOptions o;
  o.level = level;
  o.surface_fit = fit;
  if (name == "truncated_cylinder") return {truncated_cylinder<E>(1.0, 0.5, o)};
  if (name == "bottom_mounted_cylinder") {
    o.water_depth = 2.0;
    return {bottom_mounted_cylinder<E>(1.0, o)};
  }
  if (name == "hemisphere") return {hemisphere<E>(1.0, o)};
  if (name == "barge") return {barge<E>(3.0, 1.0, 0.4, o)};
  if (name == "horizontal_cylinder") return {horizontal_cylinder<E>(1.0, 3.0, o)};
  // (f) placement: a truncated cylinder and a yawed barge, each in its own box
  o.placement = {-2.5, 0.0, 0.5, 0};
  auto a = truncated_cylinder<E>(1.0, 0.5, o);
  o.placement = {2.5, 0.5, 0.3, 1};
  auto b = barge<E>(2.0, 1.0, 0.4, o);
  return {a, b};
}

struct Row {
  std::string shape;
  int level = 0, nodes = 0, elements = 0, sj_nodes = 0, max_front = 0, cells_per_quarter_arc = 0;
  double min_scaled_jacobian = 0, volume = 0, volume_exact = 0, area = 0, area_exact = 0;
};

/// The nodes of S_J (the boxes' submerged faces): the unknowns of the dense boundary-integral block.
template <class E>
int count_sj_nodes(const Mesh<E>& m)
{
  std::set<int> nodes;
  for (const auto& f : m.boundary_faces)
    if (f.tag.kind == cfebi::mesh::BoundaryKind::box_face)
      for (int id : m.face_nodes(f)) nodes.insert(id);
  return static_cast<int>(nodes.size());
}

/// The largest front of the solver's element ordering, one variable per node.
template <class E>
int max_front_width(const Mesh<E>& m)
{
  cfebi::solver::ElementTopology topology(m.n_nodes());
  for (const auto& el : m.elements) topology.add_element(std::span<const int>(el.data(), el.size()));
  const auto order = cfebi::solver::order_elements(topology);
  return cfebi::solver::symbolic_front(topology, order, {}, 1).max_front;
}

// 3. One row per shape and level -----------------------------------------------------------
template <class E>
Row row(const std::string& name, int level, const Options& opt)
{
  const auto parts = shape<E>(name, level, opt.fit);
  const Mesh<E> m = parts.size() == 1 ? parts[0].mesh : combine(parts);
  check_mesh(m);  // Jacobians, box faces, bodies inside, boxes pierce and are disjoint
  Row r;
  r.shape = name;
  r.level = level;
  r.nodes = m.n_nodes();
  r.elements = m.n_elements();
  r.sj_nodes = count_sj_nodes(m);
  r.min_scaled_jacobian = min_scaled_jacobian(m);
  r.cells_per_quarter_arc = parts[0].cells_per_quarter_arc;
  for (const auto& p : parts) {
    r.volume_exact += p.exact_volume;
    r.area_exact += p.exact_waterplane_area;
  }
  if (name == "bottom_mounted_cylinder") {
    // its wetted faces do not close its volume (the footprint is on the seabed): use the fluid
    const auto v = cfebi::hydro::volume_and_waterplane_from_fluid(m, 0);
    r.volume = v[0];
    r.area = v[1];
  } else {
    for (const auto& h : cfebi::hydro::hydrostatics(m, 1025.0)) {
      r.volume += h.volume;
      r.area += h.waterplane_area;
    }
  }
  r.max_front = max_front_width(m);
  if (opt.vtu && level == 1) cfebi::io::write_vtu(opt.output + "/03-" + name + ".vtu", m);
  return r;
}

template <class E>
int run(const Options& opt)
{
  const std::vector<std::string> names{"truncated_cylinder", "bottom_mounted_cylinder", "hemisphere", "barge",
                                       "horizontal_cylinder", "placed_pair"};
  std::vector<Row> rows;
  for (const auto& n : names)
    for (int level = 1; level <= opt.levels; ++level) rows.push_back(row<E>(n, level, opt));

  if (opt.csv) {
    std::printf("shape,level,nodes,elements,sj_nodes,volume,volume_exact,waterplane_area,waterplane_area_exact,"
                "max_front_width,min_scaled_jacobian\n");
    for (const auto& r : rows)
      std::printf("%s,%d,%d,%d,%d,%.17g,%.17g,%.17g,%.17g,%d,%.6f\n", r.shape.c_str(), r.level, r.nodes, r.elements,
                  r.sj_nodes, r.volume, r.volume_exact, r.area, r.area_exact, r.max_front, r.min_scaled_jacobian);
  } else {
    std::printf("%s elements%s; volume and waterplane area from the wetted faces (divergence theorem)\n\n",
                E::n_nodes == 20 ? "Hex20" : "Hex27",
                E::n_nodes != 20                           ? ""
                : opt.fit == SurfaceFit::mean_preserving ? " (mean-preserving fit on the sphere)"
                                                           : " (interpolating fit on the sphere)");
    std::printf("%-24s %5s %6s %8s %8s %8s %6s %12s %10s %10s %6s\n", "shape", "level", "arc/4", "nodes", "elements",
                "sj_nodes", "min sJ", "volume", "rel.err V", "rel.err A", "front");
    for (const auto& r : rows)
      std::printf("%-24s %5d %6d %8d %8d %8d %6.4f %12.8f %10.2e %10.2e %6d\n", r.shape.c_str(), r.level,
                  r.cells_per_quarter_arc, r.nodes, r.elements, r.sj_nodes, r.min_scaled_jacobian, r.volume,
                  std::abs(r.volume - r.volume_exact) / r.volume_exact,
                  std::abs(r.area - r.area_exact) / r.area_exact, r.max_front);
    std::printf("\narc/4: quadratic elements per quarter arc of the body; sj_nodes: nodes on the boxes'\n"
                "submerged faces S_J (the dense boundary-integral block); min sJ: smallest scaled Jacobian\n"
                "det J/(|J1||J2||J3|) at any element node; front: largest front of the frontal solver's\n"
                "element ordering (one unknown per node).\n");
  }

  // 4. The check (ctest): at level 3 the cylinder's volume is within 1e-6 of π a² T.
  for (const auto& r : rows)
    if (r.shape == "truncated_cylinder" && r.level == 3)
      std::fprintf(stderr, "check: truncated_cylinder level 3 relative volume error %.2e\n",
                   std::abs(r.volume - r.volume_exact) / r.volume_exact);
  return 0;
}

}  // namespace

int main(int argc, char** argv)
{
  const Options opt = parse(argc, argv);
  try {
    return opt.hex27 ? run<cfebi::element::Hex27>(opt) : run<cfebi::element::Hex20>(opt);
  } catch (const std::exception& e) {
    std::cerr << "03-meshes: " << e.what() << "\n";
    return 1;
  }
}
