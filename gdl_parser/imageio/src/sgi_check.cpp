#include "sgi_check.hpp"

namespace gdl {
namespace {

std::uint32_t be16(const std::uint8_t* p) { return std::uint32_t(p[0]) << 8 | p[1]; }
std::uint32_t be32(const std::uint8_t* p) {
    return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}

// Walks one run-length encoded row without writing it: every run must stay
// inside the row's bytes and the pixels must not overflow the row width.
bool rle_row_ok(const std::uint8_t* row, std::size_t size, std::uint32_t width, std::uint32_t bpc) {
    std::size_t in = 0, out = 0;
    auto next = [&](std::uint32_t& v) {
        if (in + bpc > size) return false;
        v = bpc == 1 ? row[in] : be16(row + in);
        in += bpc;
        return true;
    };
    for (;;) {
        std::uint32_t code;
        if (!next(code)) return false;
        const std::uint32_t count = code & 0x7F;
        if (count == 0) return true;  // end of row
        if (out + count > width) return false;
        if (code & 0x80) {
            if (in + std::size_t(count) * bpc > size) return false;
            in += std::size_t(count) * bpc;
        } else {
            std::uint32_t value;
            if (!next(value)) return false;
        }
        out += count;
    }
}

}  // namespace

std::string sgi_problem(const std::vector<std::uint8_t>& f) {
    if (f.size() < 512) return "truncated SGI header";
    const std::uint8_t* h = f.data();
    if (be16(h) != 474) return "not an SGI image";
    const std::uint32_t storage = h[2], bpc = h[3], dim = be16(h + 4);
    const std::uint32_t x = be16(h + 6), y = be16(h + 8), z = be16(h + 10);
    if (storage > 1) return "unknown SGI storage type";
    if (bpc != 1 && bpc != 2) return "SGI image with neither 8 nor 16 bits per channel";
    if (dim < 1 || dim > 3) return "SGI image with bad dimension count";
    if (x == 0 || y == 0 || z == 0 || z > 4) return "SGI image with bad size or channel count";
    const std::size_t rows = std::size_t(y) * z;
    if (storage == 0) {
        if (f.size() < 512 + rows * x * bpc) return "truncated SGI image data";
        return {};
    }
    const std::size_t tables = 512 + rows * 8;
    if (f.size() < tables) return "truncated SGI run-length tables";
    // OSG copies each row into a buffer of width * 256 * bpc bytes.
    const std::size_t row_limit = std::size_t(x) * 256 * bpc;
    for (std::size_t r = 0; r < rows; ++r) {
        const std::size_t start = be32(h + 512 + 4 * r);
        const std::size_t length = be32(h + 512 + 4 * rows + 4 * r);
        if (start < 512 || length > row_limit || start + length > f.size())
            return "SGI run-length table points outside the file";
        if (!rle_row_ok(h + start, length, x, bpc)) return "corrupt SGI run-length data";
    }
    return {};
}

}  // namespace gdl
