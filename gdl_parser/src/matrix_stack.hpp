// The NPSGDL2 matrix stack (../shared/NPSGDL2.md §3; thesis Appendix C §5).
//
// Ten levels, each holding S, R and T. IRIS GL puts points in row vectors
// (p' = p · M, translation in the last row), so a level is L = S · R · T and
// the matrix at level k is M = L_k · ... · L_0: inner levels act first.
// Matrices here are kept in that row-vector convention; `column_major()`
// gives the scene model's column-vector form.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include <array>

namespace gdl::detail {

using RowMat4 = Eigen::Matrix4d;  // row-vector convention: p' = p * M

class MatrixStack {
public:
    static constexpr int kLevels = 10;

    MatrixStack();
    int level() const { return top_; }
    bool push();  // false when all ten levels are in use
    bool pop();   // false at level 0

    void set_scale(double sx, double sy, double sz);
    void set_rotate(double degrees, char axis);
    void set_translate(double tx, double ty, double tz);
    void set_rotate_matrix(const RowMat4& m);  // loadmatrix
    void reset_level();                        // localmatrix

    // The matrix applied to vertices now, including the includer's (`outer`).
    const RowMat4& current() const;
    // Inverse transpose of current()'s upper 3x3, for normals (row vectors).
    const Eigen::Matrix3d& normal_matrix() const;
    void set_outer(const RowMat4& outer) {
        outer_ = outer;
        dirty_ = true;
    }

private:
    struct Level {
        RowMat4 s = RowMat4::Identity(), r = RowMat4::Identity(), t = RowMat4::Identity();
    };
    std::array<Level, kLevels> levels_;
    int top_ = 0;
    RowMat4 outer_ = RowMat4::Identity();
    mutable RowMat4 current_;
    mutable Eigen::Matrix3d normal_;
    mutable bool dirty_ = true;
    void update() const;
};

inline Eigen::Vector3d transform_point(const RowMat4& m, const Eigen::Vector3d& p) {
    // The row vector (x y z 1) times m, written out: building the homogeneous
    // vector in memory and reading it back as one stalls the CPU's
    // store-to-load forwarding, once for every vertex of a model.
    const double x = p.x(), y = p.y(), z = p.z();
    auto column = [&](int j) { return x * m(0, j) + y * m(1, j) + z * m(2, j) + m(3, j); };
    const Eigen::Vector3d r(column(0), column(1), column(2));
    const double w = column(3);
    if (w != 1.0 && w != 0.0) return r / w;
    return r;
}

}  // namespace gdl::detail
