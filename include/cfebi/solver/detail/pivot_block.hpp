#pragma once
/// \file
/// One eliminated block of the frontal factorisation and its storage (in memory, or in a
/// binary scratch file when the solver runs out of core).
///
/// A block eliminates k pivots out of a front of n variables. With p the pivot variables and
/// r the n − k others ("rest") at that moment, the front is
///
///   symmetric (LDLᵀ, plain transpose):  [A_pp A_pr; A_rp A_rr] = [L11 0; L21 I] [D 0; 0 S] [L11ᵀ L21ᵀ; 0 I]
///   unsymmetric (LU):                   [A_pp A_pr; A_rp A_rr] = [L11 0; L21 I] [U11 U12; 0 S]
///
/// with L11 unit lower triangular, D block diagonal (1×1 and 2×2 blocks), S the Schur
/// complement left in the front. In the unsymmetric case the pivot rows (equations) and pivot
/// columns (unknowns) may be different variables; rest_rows and rest_cols then differ too.

#include <cfebi/core/error.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

namespace cfebi::solver::detail {

template <class Scalar>
using DenseMatrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

template <class Scalar>
struct PivotBlock {
  bool symmetric = true;
  std::vector<int> pivot_rows;   ///< k equations eliminated (symmetric: also the unknowns)
  std::vector<int> pivot_cols;   ///< k unknowns eliminated (unsymmetric only)
  std::vector<int> rest_rows;    ///< the other front equations at elimination time
  std::vector<int> rest_cols;    ///< the other front unknowns (unsymmetric only)
  DenseMatrix<Scalar> pivot;     ///< k×k: strictly lower part L11; unsymmetric: upper part U11
  std::vector<Scalar> d_diag;    ///< symmetric: diagonal of D
  std::vector<Scalar> d_sub;     ///< symmetric: D(i+1, i) (zero unless i, i+1 is a 2×2 pivot)
  DenseMatrix<Scalar> lower;     ///< |rest_rows| × k: L21
  DenseMatrix<Scalar> upper;     ///< k × |rest_cols|: U12 (unsymmetric only)

  int n_pivots() const { return static_cast<int>(pivot_rows.size()); }

  std::size_t bytes() const
  {
    const std::size_t ints = pivot_rows.size() + pivot_cols.size() + rest_rows.size() + rest_cols.size();
    const std::size_t scalars = static_cast<std::size_t>(pivot.size() + lower.size() + upper.size()) +
                                d_diag.size() + d_sub.size();
    return ints * sizeof(int) + scalars * sizeof(Scalar);
  }

  /// Multiplies x (k × r) by D⁻¹ in place.
  template <class Derived>
  void apply_d_inverse(Eigen::MatrixBase<Derived>& x) const
  {
    const int k = n_pivots();
    for (int i = 0; i < k;) {
      if (i + 1 < k && d_sub[static_cast<std::size_t>(i)] != Scalar(0)) {
        const Scalar a = d_diag[static_cast<std::size_t>(i)], b = d_sub[static_cast<std::size_t>(i)],
                     c = d_diag[static_cast<std::size_t>(i) + 1];
        const Scalar det = a * c - b * b;
        for (Eigen::Index j = 0; j < x.cols(); ++j) {
          const Scalar x0 = x(i, j), x1 = x(i + 1, j);
          x(i, j) = (c * x0 - b * x1) / det;
          x(i + 1, j) = (a * x1 - b * x0) / det;
        }
        i += 2;
      } else {
        x.row(i) /= d_diag[static_cast<std::size_t>(i)];
        i += 1;
      }
    }
  }
};

/// Gathers rows `index` of y into a dense block.
template <class Scalar>
DenseMatrix<Scalar> gather(const DenseMatrix<Scalar>& y, const std::vector<int>& index)
{
  DenseMatrix<Scalar> out(static_cast<Eigen::Index>(index.size()), y.cols());
  for (std::size_t i = 0; i < index.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = y.row(index[i]);
  return out;
}

template <class Scalar>
void scatter(DenseMatrix<Scalar>& y, const std::vector<int>& index, const DenseMatrix<Scalar>& values)
{
  for (std::size_t i = 0; i < index.size(); ++i) y.row(index[i]) = values.row(static_cast<Eigen::Index>(i));
}

/// Forward step of one block on the global right-hand sides y (rows indexed by equation):
/// c = L11⁻¹ y_p, y_r −= L21 c, then y_p = c (unsymmetric) or D⁻¹ c (symmetric).
template <class Scalar>
void forward(const PivotBlock<Scalar>& block, DenseMatrix<Scalar>& y)
{
  if (y.cols() == 0) return;  // factorisation without right-hand sides (Eigen's solve of an empty block binds a null reference)
  DenseMatrix<Scalar> c = gather(y, block.pivot_rows);
  block.pivot.template triangularView<Eigen::UnitLower>().solveInPlace(c);
  if (!block.rest_rows.empty()) {
    DenseMatrix<Scalar> rest = gather(y, block.rest_rows);
    rest.noalias() -= block.lower * c;
    scatter(y, block.rest_rows, rest);
  }
  if (block.symmetric) block.apply_d_inverse(c);
  scatter(y, block.pivot_rows, c);
}

/// Backward step: x_p from y_p and the already known x_r (rows of x indexed by unknown).
template <class Scalar>
void backward(const PivotBlock<Scalar>& block, const DenseMatrix<Scalar>& y, DenseMatrix<Scalar>& x)
{
  if (x.cols() == 0) return;
  DenseMatrix<Scalar> t = gather(y, block.pivot_rows);
  if (block.symmetric) {
    if (!block.rest_rows.empty()) t.noalias() -= block.lower.transpose() * gather(x, block.rest_rows);
    block.pivot.template triangularView<Eigen::UnitLower>().transpose().solveInPlace(t);
    scatter(x, block.pivot_rows, t);
  } else {
    if (!block.rest_cols.empty()) t.noalias() -= block.upper * gather(x, block.rest_cols);
    block.pivot.template triangularView<Eigen::Upper>().solveInPlace(t);
    scatter(x, block.pivot_cols, t);
  }
}

/// The sequence of eliminated blocks, kept in memory or written to a binary file.
template <class Scalar>
class BlockStore {
public:
  BlockStore() = default;
  BlockStore(const BlockStore&) = delete;
  BlockStore& operator=(const BlockStore&) = delete;
  ~BlockStore() { close(); }

  /// In core (path empty) or out of core in the file `path` (created, truncated, removed by
  /// the destructor).
  void open(const std::filesystem::path& path)
  {
    close();
    blocks_.clear();
    offsets_.clear();
    bytes_ = 0;
    path_ = path;
    if (!path_.empty()) {
      file_.open(path_, std::ios::binary | std::ios::in | std::ios::out | std::ios::trunc);
      CFEBI_REQUIRE(file_.is_open(), "cannot open the scratch file " << path_ << " for the factors");
    }
  }

  bool out_of_core() const { return !path_.empty(); }
  int size() const { return out_of_core() ? static_cast<int>(offsets_.size()) : static_cast<int>(blocks_.size()); }
  std::size_t bytes() const { return bytes_; }

  void push(PivotBlock<Scalar>&& block)
  {
    bytes_ += block.bytes();
    if (!out_of_core()) {
      blocks_.push_back(std::move(block));
      return;
    }
    file_.seekp(0, std::ios::end);
    offsets_.push_back(static_cast<std::streamoff>(file_.tellp()));
    const std::int32_t header[4] = {block.symmetric ? 1 : 0, block.n_pivots(),
                                    static_cast<std::int32_t>(block.rest_rows.size()),
                                    static_cast<std::int32_t>(block.rest_cols.size())};
    write(header, 4);
    write(block.pivot_rows.data(), block.pivot_rows.size());
    write(block.pivot_cols.data(), block.pivot_cols.size());
    write(block.rest_rows.data(), block.rest_rows.size());
    write(block.rest_cols.data(), block.rest_cols.size());
    write(block.pivot.data(), static_cast<std::size_t>(block.pivot.size()));
    write(block.d_diag.data(), block.d_diag.size());
    write(block.d_sub.data(), block.d_sub.size());
    write(block.lower.data(), static_cast<std::size_t>(block.lower.size()));
    write(block.upper.data(), static_cast<std::size_t>(block.upper.size()));
    CFEBI_NUMERIC_CHECK(file_.good(), "writing the factors to " << path_ << " failed (disk full?)");
  }

  /// Block i (a reference into memory, or read from the file into `buffer`).
  const PivotBlock<Scalar>& get(int i, PivotBlock<Scalar>& buffer)
  {
    if (!out_of_core()) return blocks_[static_cast<std::size_t>(i)];
    file_.flush();
    return read_block(file_, i, buffer);
  }

  /// Makes every pushed block readable through reader() (after the last push).
  void flush()
  {
    if (file_.is_open()) file_.flush();
    CFEBI_NUMERIC_CHECK(!file_.is_open() || file_.good(), "writing the factors to " << path_ << " failed (disk full?)");
  }

  /// A reader of the stored blocks for one pass through them (get(i, buffer, reader)): in
  /// core nothing, out of core a stream of its own on the scratch file, so that passes may run
  /// concurrently once the factorisation is complete.
  std::ifstream reader() const
  {
    std::ifstream in;
    if (out_of_core()) {
      in.open(path_, std::ios::binary);
      CFEBI_REQUIRE(in.is_open(), "cannot reopen the scratch file " << path_ << " of the factors");
    }
    return in;
  }

  /// Block i through `in` (from reader()): a reference into memory or read into `buffer`.
  const PivotBlock<Scalar>& get(int i, PivotBlock<Scalar>& buffer, std::istream& in) const
  {
    if (!out_of_core()) return blocks_[static_cast<std::size_t>(i)];
    return read_block(in, i, buffer);
  }

private:
  const PivotBlock<Scalar>& read_block(std::istream& file, int i, PivotBlock<Scalar>& buffer) const
  {
    file.seekg(offsets_[static_cast<std::size_t>(i)]);
    std::int32_t header[4];
    read_from(file, header, 4);
    buffer.symmetric = header[0] != 0;
    const int k = header[1], nr = header[2], nc = header[3];
    buffer.pivot_rows.resize(static_cast<std::size_t>(k));
    buffer.pivot_cols.resize(buffer.symmetric ? 0u : static_cast<std::size_t>(k));
    buffer.rest_rows.resize(static_cast<std::size_t>(nr));
    buffer.rest_cols.resize(static_cast<std::size_t>(nc));
    read_from(file, buffer.pivot_rows.data(), buffer.pivot_rows.size());
    read_from(file, buffer.pivot_cols.data(), buffer.pivot_cols.size());
    read_from(file, buffer.rest_rows.data(), buffer.rest_rows.size());
    read_from(file, buffer.rest_cols.data(), buffer.rest_cols.size());
    buffer.pivot.resize(k, k);
    read_from(file, buffer.pivot.data(), static_cast<std::size_t>(buffer.pivot.size()));
    buffer.d_diag.resize(buffer.symmetric ? static_cast<std::size_t>(k) : 0u);
    buffer.d_sub.resize(buffer.symmetric ? static_cast<std::size_t>(k) : 0u);
    read_from(file, buffer.d_diag.data(), buffer.d_diag.size());
    read_from(file, buffer.d_sub.data(), buffer.d_sub.size());
    buffer.lower.resize(nr, k);
    read_from(file, buffer.lower.data(), static_cast<std::size_t>(buffer.lower.size()));
    buffer.upper.resize(buffer.symmetric ? 0 : k, buffer.symmetric ? 0 : nc);
    read_from(file, buffer.upper.data(), static_cast<std::size_t>(buffer.upper.size()));
    CFEBI_NUMERIC_CHECK(file.good(), "reading the factors back from " << path_ << " failed");
    return buffer;
  }

  template <class T>
  static void read_from(std::istream& file, T* data, std::size_t n)
  {
    if (n > 0) file.read(reinterpret_cast<char*>(data), static_cast<std::streamsize>(n * sizeof(T)));
  }
  template <class T>
  void write(const T* data, std::size_t n)
  {
    if (n > 0) file_.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(n * sizeof(T)));
  }
  void close()
  {
    if (file_.is_open()) file_.close();
    if (!path_.empty()) {
      std::error_code ignored;
      std::filesystem::remove(path_, ignored);
    }
  }

  std::vector<PivotBlock<Scalar>> blocks_;
  std::vector<std::streamoff> offsets_;
  std::filesystem::path path_;
  std::fstream file_;
  std::size_t bytes_ = 0;
};

}  // namespace cfebi::solver::detail
