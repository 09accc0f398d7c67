#pragma once
/// \file
/// Global assembly on a Mesh<E> (mesh.hpp) into Eigen sparse matrices:
///
///   K_s = Σ_e K_e                                   assemble_stiffness(mesh)
///   M_F = Σ_{faces of kind k} M_f                   assemble_face_mass(mesh, BoundaryKind::free_surface)
///   P   = Σ_{faces selected} ∫ g(x, n) N_a dS       assemble_face_load(mesh, select, g)
///
/// Rows and columns are the mesh's node indices. n is the unit normal pointing out of the
/// element (out of the FE region V1 on its boundary). The element-level pieces are in
/// element_matrices.hpp; the rules are template parameters as there.
///
///   auto ks = cfebi::fem::assemble_stiffness(mesh);
///   auto mf = cfebi::fem::assemble_face_mass(mesh, cfebi::mesh::BoundaryKind::free_surface);
///   Eigen::SparseMatrix<double> k1 = ks - nu * mf;

#include <cfebi/fem/element_matrices.hpp>
#include <cfebi/mesh/mesh.hpp>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <concepts>
#include <vector>

namespace cfebi::fem {

namespace detail {
template <class E>
void check_connectivity(const mesh::Mesh<E>& mesh)
{
  for (int e = 0; e < mesh.n_elements(); ++e)
    for (int a : mesh.elements[e])
      CFEBI_REQUIRE(a >= 0 && a < mesh.n_nodes(),
                    "element " << e << " refers to node " << a << ", outside [0, " << mesh.n_nodes() << ")");
}
}  // namespace detail

/// K_s = ∫_V ∇N_a · ∇N_b over the whole mesh. Throws cfebi::invalid_argument naming the element
/// and the point if an element is inverted.
template <element::Element E, class Rule = DefaultRule<E>>
Eigen::SparseMatrix<double> assemble_stiffness(const mesh::Mesh<E>& mesh)
{
  detail::check_connectivity(mesh);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(mesh.n_elements()) * E::n_nodes * E::n_nodes);
  for (int e = 0; e < mesh.n_elements(); ++e) {
    const auto k = element_stiffness<E, Rule>(mesh::cell_coordinates(mesh, e), e);
    const auto& conn = mesh.elements[e];
    for (int a = 0; a < E::n_nodes; ++a)
      for (int b = 0; b < E::n_nodes; ++b) t.emplace_back(conn[a], conn[b], k(a, b));
  }
  Eigen::SparseMatrix<double> k(mesh.n_nodes(), mesh.n_nodes());
  k.setFromTriplets(t.begin(), t.end());
  return k;
}

/// M = ∫ N_a N_b over the boundary faces for which select(face) is true (select takes a
/// mesh::BoundaryFace).
template <element::ElementWithFaces E, class Rule = DefaultRule<typename E::FaceElement>, class Select>
  requires std::predicate<Select, const mesh::BoundaryFace&>
Eigen::SparseMatrix<double> assemble_face_mass(const mesh::Mesh<E>& mesh, Select&& select)
{
  detail::check_connectivity(mesh);
  constexpr int nf = E::FaceElement::n_nodes;
  std::vector<Eigen::Triplet<double>> t;
  for (const auto& face : mesh.boundary_faces) {
    if (!select(face)) continue;
    const auto m = face_mass<E, Rule>(mesh::cell_coordinates(mesh, face.element), face.local_face);
    const auto nodes = mesh.face_nodes(face);
    for (int a = 0; a < nf; ++a)
      for (int b = 0; b < nf; ++b) t.emplace_back(nodes[a], nodes[b], m(a, b));
  }
  Eigen::SparseMatrix<double> m(mesh.n_nodes(), mesh.n_nodes());
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

/// M = ∫ N_a N_b over the boundary faces of the given kind (e.g. free_surface: M_F).
template <element::ElementWithFaces E, class Rule = DefaultRule<typename E::FaceElement>>
Eigen::SparseMatrix<double> assemble_face_mass(const mesh::Mesh<E>& mesh, mesh::BoundaryKind kind)
{
  return assemble_face_mass<E, Rule>(mesh, [kind](const mesh::BoundaryFace& f) { return f.tag.kind == kind; });
}

/// P_a = Σ ∫ g(x, n, face) N_a dS over the boundary faces with select(face) true;
/// g(const Point3& x, const Point3& outward_unit_normal, const BoundaryFace& face) → double.
template <element::ElementWithFaces E, class Rule = DefaultRule<typename E::FaceElement>, class Select, class G>
  requires std::predicate<Select, const mesh::BoundaryFace&>
Eigen::VectorXd assemble_face_load(const mesh::Mesh<E>& mesh, Select&& select, G&& g)
{
  detail::check_connectivity(mesh);
  constexpr int nf = E::FaceElement::n_nodes;
  Eigen::VectorXd p = Eigen::VectorXd::Zero(mesh.n_nodes());
  for (const auto& face : mesh.boundary_faces) {
    if (!select(face)) continue;
    const auto pe = face_load<E, Rule>(mesh::cell_coordinates(mesh, face.element), face.local_face,
                                       [&](const auto& x, const auto& n) { return g(x, n, face); });
    const auto nodes = mesh.face_nodes(face);
    for (int a = 0; a < nf; ++a) p(nodes[a]) += pe(a);
  }
  return p;
}

/// Neumann load ∫ g(x, n) N_a dS over the boundary faces of the given kind.
template <element::ElementWithFaces E, class Rule = DefaultRule<typename E::FaceElement>, class G>
Eigen::VectorXd assemble_neumann_load(const mesh::Mesh<E>& mesh, mesh::BoundaryKind kind, G&& g)
{
  return assemble_face_load<E, Rule>(
      mesh, [kind](const mesh::BoundaryFace& f) { return f.tag.kind == kind; },
      [&](const auto& x, const auto& n, const mesh::BoundaryFace&) { return g(x, n); });
}

}  // namespace cfebi::fem
