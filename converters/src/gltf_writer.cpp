// glTF 2.0 writer (.glb, or .gltf with a .bin and PNGs beside it).
//
// The layout is planned first and the JSON written with every offset known,
// so the binary data streams straight from the export model to the file
// without a second in-memory copy of the meshes.
#include "gltf_animation.hpp"
#include "gltf_json.hpp"
#include "gdl/output_file.hpp"
#include "writers.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <exception>
#include <system_error>
#include <thread>

namespace gdl {
namespace {

using json = nlohmann::ordered_json;

constexpr int kFloat = 5126, kUByte = 5121, kUShort = 5123, kUInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

int index_type(std::size_t vertex_count) {
    // glTF forbids the largest value of the type (primitive restart), hence <=.
    if (vertex_count <= 0xFF) return kUByte;
    if (vertex_count <= 0xFFFF) return kUShort;
    return kUInt;
}

std::size_t component_size(int type) { return type == kUByte ? 1 : type == kUShort ? 2 : 4; }

std::size_t pad4(std::size_t n) { return (n + 3) & ~std::size_t(3); }

enum class Attribute { Position, Normal, TexCoord, Color, Indices, Floats };

// One bufferView of the BIN chunk, in write order.
struct Block {
    Attribute what;
    std::uint32_t node = 0, primitive = 0;
    std::size_t offset = 0, length = 0;
    int image = -1;                              // for image blocks (glb)
    const std::vector<float>* floats = nullptr;  // Floats: animation keys, as they are
};

class GltfWriter {
public:
    GltfWriter(const ExportModel& model, const std::string& path, bool binary,
               const GltfAnimation* animation)
        : model_(model), path_(path), binary_(binary), animation_(animation) {}

    void write() {
        GltfDocument doc(model_, path_, binary_);
        plan(doc);
        // Names come from file names, which are bytes; glTF's JSON is UTF-8.
        const std::string text =
            doc.root().dump(-1, ' ', false, GltfDocument::json::error_handler_t::replace);
        OutputSet outputs;
        if (binary_) {
            OutputFile& out = outputs.add(path_);
            write_glb(out, text);
        } else {
            if (bin_length_ > 0) write_bin(outputs.add(doc.bin_path()), 0);
            for (std::size_t i = 0; i < doc.used_images().size(); ++i) {
                const ExportImage& img = model_.images[doc.used_images()[i]];
                outputs.add(doc.image_path(i)).write(img.png.data(), img.png.size());
            }
            outputs.add(path_).write(text);  // last: the .gltf names the others
        }
        outputs.commit();
    }

private:
    std::size_t add_block(GltfDocument& doc, Attribute what, std::uint32_t node, std::uint32_t prim,
                          std::size_t length, int target) {
        Block b{what, node, prim, bin_length_, length, -1, nullptr};
        blocks_.push_back(b);
        bin_length_ = pad4(bin_length_ + length);
        return doc.add_buffer_view(b.offset, length, target);
    }

    void plan(GltfDocument& doc) {
        for (std::uint32_t n = 0; n < model_.nodes.size(); ++n) {
            const ExportNode& node = model_.nodes[n];
            json prims = json::array();
            for (std::uint32_t k = 0; k < node.primitives.size(); ++k) {
                const ExportPrimitive& p = node.primitives[k];
                const std::size_t count = p.vertices.size();
                json attributes = json::object();
                std::size_t v = add_block(doc, Attribute::Position, n, k, count * 12, kArrayBuffer);
                attributes["POSITION"] = doc.add_accessor(v, kFloat, count, "VEC3", &p.min, &p.max);
                // Flat facets leave NORMAL out: glTF's readers must then
                // compute flat normals, which are exactly the facets' own.
                if (p.normals && !p.flat_normals) {
                    v = add_block(doc, Attribute::Normal, n, k, count * 12, kArrayBuffer);
                    attributes["NORMAL"] = doc.add_accessor(v, kFloat, count, "VEC3");
                }
                if (p.texcoords) {
                    v = add_block(doc, Attribute::TexCoord, n, k, count * 8, kArrayBuffer);
                    attributes["TEXCOORD_0"] = doc.add_accessor(v, kFloat, count, "VEC2");
                }
                if (p.colors) {
                    v = add_block(doc, Attribute::Color, n, k, count * 16, kArrayBuffer);
                    attributes["COLOR_0"] = doc.add_accessor(v, kFloat, count, "VEC4");
                }
                const int itype = index_type(count);
                v = add_block(doc, Attribute::Indices, n, k,
                              p.indices.size() * component_size(itype), kElementArrayBuffer);
                json prim;
                prim["attributes"] = std::move(attributes);
                prim["indices"] = doc.add_accessor(v, itype, p.indices.size(), "SCALAR");
                prim["material"] = doc.material(p.material);
                prim["mode"] = p.lines ? 1 : 4;
                prims.push_back(std::move(prim));
            }
            doc.set_mesh(n, std::move(prims));
        }
        if (animation_) plan_animation(doc, *animation_);
        if (binary_) {
            // Images go after the meshes and the animation, inside the same BIN chunk.
            for (std::size_t i = 0; i < doc.used_images().size(); ++i) {
                const ExportImage& img = model_.images[doc.used_images()[i]];
                Block b{Attribute::Indices,        0,      0, bin_length_, img.png.size(),
                        int(doc.used_images()[i]), nullptr};
                blocks_.push_back(b);
                bin_length_ = pad4(bin_length_ + img.png.size());
                doc.set_image_view(i, doc.add_buffer_view(b.offset, b.length, 0));
            }
        }
        doc.finish(bin_length_);
    }

    std::size_t add_floats(GltfDocument& doc, const std::vector<float>& floats) {
        Block b{Attribute::Floats, 0, 0, bin_length_, floats.size() * 4, -1, &floats};
        blocks_.push_back(b);
        bin_length_ = pad4(bin_length_ + b.length);
        return doc.add_buffer_view(b.offset, b.length, 0);  // no target: not vertex data
    }

    // One sampler and one channel per track; key times written once however
    // many tracks share them.
    void plan_animation(GltfDocument& doc, const GltfAnimation& a) {
        std::vector<std::size_t> time_accessor;
        for (const std::vector<float>& t : a.times)
            time_accessor.push_back(
                doc.add_scalar_accessor(add_floats(doc, t), t.size(), t.front(), t.back()));
        json samplers = json::array(), channels = json::array();
        for (const GltfTrack& track : a.tracks) {
            const bool rotation = track.path == AnimatedPath::Rotation;
            const std::size_t keys = a.times[track.times].size();
            const std::size_t output = doc.add_accessor(add_floats(doc, track.values), kFloat, keys,
                                                        rotation ? "VEC4" : "VEC3");
            samplers.push_back({{"input", time_accessor[track.times]},
                                {"interpolation", "LINEAR"},
                                {"output", output}});
            channels.push_back(
                {{"sampler", samplers.size() - 1},
                 {"target",
                  {{"node", track.node}, {"path", rotation ? "rotation" : "translation"}}}});
        }
        for (const auto& [node, pose] : a.poses) doc.set_pose(node, pose);
        if (!channels.empty())
            doc.add_animation({{"name", a.name},
                               {"channels", std::move(channels)},
                               {"samplers", std::move(samplers)}});
    }

    void write_glb(OutputFile& out, std::string text) {
        text.resize(pad4(text.size()), ' ');  // the spec pads JSON with spaces
        const std::uint64_t total = 12 + 8 + text.size() + (bin_length_ > 0 ? 8 + bin_length_ : 0);
        if (total > 0xFFFFFFFFull)
            throw OutputError("cannot write '" + path_ + "': over 4 GiB, too big for .glb");
        const std::uint32_t header[] = {0x46546C67u, 2u, std::uint32_t(total),
                                        std::uint32_t(text.size()), 0x4E4F534Au};
        out.write(header, sizeof header);
        out.write(text);
        if (bin_length_ > 0) {
            const std::uint32_t chunk[] = {std::uint32_t(bin_length_), 0x004E4942u};
            out.write(chunk, sizeof chunk);
            write_bin(out, sizeof header + text.size() + sizeof chunk);
        }
    }

    // A piece of the BIN data: elements [first, first + count) of a block.
    struct Piece {
        const Block* block;
        std::size_t first, count;
    };

    std::size_t element_size(const Block& b) const {
        switch (b.what) {
        case Attribute::Position:
        case Attribute::Normal: return 12;
        case Attribute::TexCoord: return 8;
        case Attribute::Color: return 16;
        case Attribute::Floats: return 4;
        case Attribute::Indices:
            if (b.image >= 0) return 1;
            return component_size(index_type(primitive(b).vertices.size()));
        }
        return 1;
    }

    const ExportPrimitive& primitive(const Block& b) const {
        return model_.nodes[b.node].primitives[b.primitive];
    }

    // The BIN data, from `base` in the file, after the bytes written so far.
    // Each block is cut into pieces that fill a staging buffer (no per-vertex
    // allocation, no copy of the whole mesh). A large output is filled and
    // written on two threads, each piece at its own offset: the layout is
    // planned, so no piece waits for another.
    void write_bin(OutputFile& out, std::uint64_t base) {
        constexpr std::size_t kPieceBytes = std::size_t(1) << 20;
        std::vector<Piece> pieces;
        for (const Block& b : blocks_) {
            const std::size_t size = element_size(b);
            const std::size_t count = b.length / size;
            const std::size_t step =
                b.image >= 0 ? count : std::max<std::size_t>(1, kPieceBytes / size);
            for (std::size_t first = 0; first < count; first += step)
                pieces.push_back({&b, first, std::min(step, count - first)});
        }
        const bool parallel = !out.direct() && bin_length_ >= 4 * kPieceBytes &&
                              std::thread::hardware_concurrency() > 1;
        if (!parallel) {
            static const char zeros[4] = {0, 0, 0, 0};  // alignment padding
            Staging staging;
            std::size_t written = 0;
            for (const Piece& piece : pieces) {
                const std::size_t at =
                    piece.block->offset + piece.first * element_size(*piece.block);
                out.write(zeros, at - written);
                const auto [data, size] = bytes_of(piece, staging);
                out.write(data, size);
                written = at + size;
            }
            out.write(zeros, bin_length_ - written);
            return;
        }
        // Padding is never written: the file is made its full size first,
        // and what is not written reads as zeros.
        out.begin_random_access(base + bin_length_);
        std::atomic<std::size_t> next{0};
        std::atomic<bool> failed{false};
        auto work = [&] {
            Staging staging;
            for (std::size_t i; !failed && (i = next++) < pieces.size();) {
                const Piece& piece = pieces[i];
                const auto [data, size] = bytes_of(piece, staging);
                out.write_at(base + piece.block->offset + piece.first * element_size(*piece.block),
                             data, size);
            }
        };
        std::exception_ptr helper_failure;
        std::thread helper;
        try {
            helper = std::thread([&] {
                try {
                    work();
                } catch (...) {
                    failed = true;
                    helper_failure = std::current_exception();
                }
            });
        } catch (const std::system_error&) {
            // No thread to be had (a process or memory limit): this one does all.
        }
        try {
            work();
        } catch (...) {
            failed = true;
            if (helper.joinable()) helper.join();
            throw;
        }
        if (helper.joinable()) helper.join();
        if (helper_failure) std::rethrow_exception(helper_failure);
    }

    struct Staging {
        std::vector<float> floats;
        std::vector<std::uint32_t> ints;  // indices held as a range
        std::vector<std::uint16_t> shorts;
        std::vector<std::uint8_t> bytes;
    };

    // The bytes of a piece: in `staging`, or straight from the model.
    std::pair<const void*, std::size_t> bytes_of(const Piece& piece, Staging& staging) const {
        const Block& b = *piece.block;
        if (b.image >= 0) {
            const auto& png = model_.images[std::size_t(b.image)].png;
            return {png.data(), png.size()};
        }
        if (b.floats) return {b.floats->data() + piece.first, piece.count * 4};
        const ExportNode& n = model_.nodes[b.node];
        const ExportPrimitive& p = primitive(b);
        const std::size_t first = piece.first, m = piece.count;
        if (b.what == Attribute::Indices) {
            const IndexList& idx = p.indices;
            switch (index_type(p.vertices.size())) {
            case kUInt:
                if (!idx.is_range()) return {idx.data() + first, m * 4};
                staging.ints.resize(m);
                for (std::size_t i = 0; i < m; ++i) staging.ints[i] = idx[first + i];
                return {staging.ints.data(), m * 4};
            case kUShort:
                staging.shorts.resize(m);
                for (std::size_t i = 0; i < m; ++i)
                    staging.shorts[i] = std::uint16_t(idx[first + i]);
                return {staging.shorts.data(), m * 2};
            default:
                staging.bytes.resize(m);
                for (std::size_t i = 0; i < m; ++i) staging.bytes[i] = std::uint8_t(idx[first + i]);
                return {staging.bytes.data(), m};
            }
        }
        if (b.what == Attribute::Position) {
            // The parser's stretch of positions, written from where it is.
            if (const float* stored = model_.stored_positions(n, p, first)) return {stored, m * 12};
        }
        staging.floats.resize(m * element_size(b) / sizeof(float));
        float* f = staging.floats.data();
        switch (b.what) {
        case Attribute::Position: model_.positions(n, p, first, m, f); break;
        case Attribute::Normal: model_.normals(n, p, first, m, f); break;
        case Attribute::TexCoord: model_.uvs(n, p, first, m, f); break;
        case Attribute::Color: model_.colors(n, p, first, m, f); break;
        case Attribute::Indices:
        case Attribute::Floats: break;
        }
        return {f, staging.floats.size() * sizeof(float)};
    }

    const ExportModel& model_;
    const std::string& path_;
    bool binary_;
    const GltfAnimation* animation_;
    std::vector<Block> blocks_;
    std::size_t bin_length_ = 0;
};

}  // namespace

void write_gltf(const ExportModel& model, const std::string& path, bool binary,
                const GltfAnimation* animation) {
    GltfWriter(model, path, binary, animation).write();
}

}  // namespace gdl
