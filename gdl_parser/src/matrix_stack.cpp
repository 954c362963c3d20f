#include "matrix_stack.hpp"

#include "gdl/scene_geometry.hpp"

#include <cmath>

namespace gdl::detail {

MatrixStack::MatrixStack() = default;

bool MatrixStack::push() {
    if (top_ + 1 >= kLevels) return false;
    levels_[std::size_t(++top_)] = Level{};
    dirty_ = true;
    return true;
}

bool MatrixStack::pop() {
    if (top_ == 0) return false;
    --top_;
    dirty_ = true;
    return true;
}

void MatrixStack::set_scale(double sx, double sy, double sz) {
    RowMat4 m = RowMat4::Identity();
    m(0, 0) = sx;
    m(1, 1) = sy;
    m(2, 2) = sz;
    levels_[std::size_t(top_)].s = m;
    dirty_ = true;
}

void MatrixStack::set_rotate(double degrees, char axis) {
    // Row vectors: the transpose of the scene model's column-vector rotation.
    const int index = axis == 'x' ? 0 : axis == 'y' ? 1 : 2;
    levels_[std::size_t(top_)].r = rotation(index, degrees).transpose();
    dirty_ = true;
}

void MatrixStack::set_translate(double tx, double ty, double tz) {
    RowMat4 m = RowMat4::Identity();
    m(3, 0) = tx;
    m(3, 1) = ty;
    m(3, 2) = tz;
    levels_[std::size_t(top_)].t = m;
    dirty_ = true;
}

void MatrixStack::set_rotate_matrix(const RowMat4& m) {
    levels_[std::size_t(top_)].r = m;
    dirty_ = true;
}

void MatrixStack::reset_level() {
    levels_[std::size_t(top_)] = Level{};
    dirty_ = true;
}

const RowMat4& MatrixStack::current() const {
    if (dirty_) update();
    return current_;
}

const Eigen::Matrix3d& MatrixStack::normal_matrix() const {
    if (dirty_) update();
    return normal_;
}

void MatrixStack::update() const {
    RowMat4 m = RowMat4::Identity();
    for (int k = top_; k >= 0; --k) {
        const Level& l = levels_[std::size_t(k)];
        m = m * (l.s * l.r * l.t);
    }
    current_ = m * outer_;
    Eigen::Matrix3d a = current_.topLeftCorner<3, 3>();
    double det = a.determinant();
    // A singular matrix (a zero scale) has no inverse; its cofactor matrix
    // still maps normals of the surviving directions.
    if (std::abs(det) > 1e-300)
        normal_ = a.inverse().transpose();
    else {
        Eigen::Matrix3d cof;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
                cof(i, j) = a(i1, j1) * a(i2, j2) - a(i1, j2) * a(i2, j1);
            }
        normal_ = cof;
    }
    dirty_ = false;
}

}  // namespace gdl::detail
