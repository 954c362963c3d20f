// glTF 2.0 writer (.glb, or .gltf with a .bin and PNGs beside it).
//
// The layout is planned first and the JSON written with every offset known,
// so the binary data streams straight from the export model to the file
// without a second in-memory copy of the meshes.
#include "gltf_json.hpp"
#include "output_file.hpp"
#include "writers.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>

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

std::size_t component_size(int type) {
    return type == kUByte ? 1 : type == kUShort ? 2 : 4;
}

std::size_t pad4(std::size_t n) { return (n + 3) & ~std::size_t(3); }

enum class Attribute { Position, Normal, TexCoord, Color, Indices };

// One bufferView of the BIN chunk, in write order.
struct Block {
    Attribute what;
    std::uint32_t node = 0, primitive = 0;
    std::size_t offset = 0, length = 0;
    int image = -1;  // for image blocks (glb)
};

class GltfWriter {
public:
    GltfWriter(const ExportModel& model, const std::string& path, bool binary)
        : model_(model), path_(path), binary_(binary) {}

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
            if (bin_length_ > 0) write_bin(outputs.add(doc.bin_path()));
            for (std::size_t i = 0; i < doc.used_images().size(); ++i) {
                const ExportImage& img = model_.images[doc.used_images()[i]];
                outputs.add(doc.image_path(i)).write(img.png.data(), img.png.size());
            }
            outputs.add(path_).write(text);  // last: the .gltf names the others
        }
        outputs.commit();
    }

private:
    std::size_t add_block(GltfDocument& doc, Attribute what, std::uint32_t node,
                          std::uint32_t prim, std::size_t length, int target) {
        Block b{what, node, prim, bin_length_, length, -1};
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
                if (p.normals) {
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
        if (binary_) {
            // Images go after the meshes, inside the same BIN chunk.
            for (std::size_t i = 0; i < doc.used_images().size(); ++i) {
                const ExportImage& img = model_.images[doc.used_images()[i]];
                Block b{Attribute::Indices, 0, 0, bin_length_, img.png.size(),
                        int(doc.used_images()[i])};
                blocks_.push_back(b);
                bin_length_ = pad4(bin_length_ + img.png.size());
                doc.set_image_view(i, doc.add_buffer_view(b.offset, b.length, 0));
            }
        }
        doc.finish(bin_length_);
    }

    void write_glb(OutputFile& out, std::string text) {
        text.resize(pad4(text.size()), ' ');  // the spec pads JSON with spaces
        const std::uint64_t total =
            12 + 8 + text.size() + (bin_length_ > 0 ? 8 + bin_length_ : 0);
        if (total > 0xFFFFFFFFull)
            throw OutputError("cannot write '" + path_ + "': over 4 GiB, too big for .glb");
        const std::uint32_t header[] = {0x46546C67u, 2u, std::uint32_t(total),
                                        std::uint32_t(text.size()), 0x4E4F534Au};
        out.write(header, sizeof header);
        out.write(text);
        if (bin_length_ > 0) {
            const std::uint32_t chunk[] = {std::uint32_t(bin_length_), 0x004E4942u};
            out.write(chunk, sizeof chunk);
            write_bin(out);
        }
    }

    // Writes the BIN data through a fixed staging buffer: no per-vertex
    // allocation and no copy of the whole mesh.
    void write_bin(OutputFile& out) {
        std::size_t written = 0;
        for (const Block& b : blocks_) {
            static const char zeros[4] = {0, 0, 0, 0};
            out.write(zeros, b.offset - written);  // alignment padding
            written = b.offset;
            if (b.image >= 0) {
                const auto& png = model_.images[std::size_t(b.image)].png;
                out.write(png.data(), png.size());
            } else {
                write_attribute(out, b);
            }
            written += b.length;
        }
        static const char zeros[4] = {0, 0, 0, 0};
        out.write(zeros, bin_length_ - written);
    }

    void write_attribute(OutputFile& out, const Block& b) {
        const ExportNode& n = model_.nodes[b.node];
        const ExportPrimitive& p = n.primitives[b.primitive];
        const std::size_t count = p.vertices.size();
        if (b.what == Attribute::Indices) {
            write_indices(out, p);
            return;
        }
        constexpr std::size_t kChunk = 16384;
        floats_.resize(kChunk * 4);
        float* const staging = floats_.data();
        for (std::size_t start = 0; start < count; start += kChunk) {
            const std::size_t end = std::min(count, start + kChunk);
            float* f = staging;
            for (std::size_t i = start; i < end; ++i) {
                switch (b.what) {
                case Attribute::Position: {
                    const Vec3f v = model_.position(n, p, i);
                    *f++ = v.x(); *f++ = v.y(); *f++ = v.z();
                    break;
                }
                case Attribute::Normal: {
                    const Vec3f v = model_.normal(n, p, i);
                    *f++ = v.x(); *f++ = v.y(); *f++ = v.z();
                    break;
                }
                case Attribute::TexCoord: {
                    const Vec2f v = model_.uv(n, p, i);
                    *f++ = v.x(); *f++ = v.y();
                    break;
                }
                case Attribute::Color: {
                    const Vec4f v = model_.color(n, p, i);
                    *f++ = v.x(); *f++ = v.y(); *f++ = v.z(); *f++ = v.w();
                    break;
                }
                case Attribute::Indices: break;
                }
            }
            out.write(staging, std::size_t(f - staging) * sizeof(float));
        }
    }

    void write_indices(OutputFile& out, const ExportPrimitive& p) {
        const int type = index_type(p.vertices.size());
        if (type == kUInt) {
            out.write(p.indices.data(), p.indices.size() * 4);
            return;
        }
        constexpr std::size_t kChunk = 32768;
        shorts_.resize(kChunk);
        bytes_.resize(kChunk);
        std::uint16_t* const staging16 = shorts_.data();
        std::uint8_t* const staging8 = bytes_.data();
        for (std::size_t start = 0; start < p.indices.size(); start += kChunk) {
            const std::size_t end = std::min(p.indices.size(), start + kChunk);
            for (std::size_t i = start; i < end; ++i) {
                if (type == kUShort) staging16[i - start] = std::uint16_t(p.indices[i]);
                else staging8[i - start] = std::uint8_t(p.indices[i]);
            }
            if (type == kUShort) out.write(staging16, (end - start) * 2);
            else out.write(staging8, end - start);
        }
    }

    const ExportModel& model_;
    const std::string& path_;
    bool binary_;
    std::vector<Block> blocks_;
    std::size_t bin_length_ = 0;
    // Staging buffers, allocated once per file.
    std::vector<float> floats_;
    std::vector<std::uint16_t> shorts_;
    std::vector<std::uint8_t> bytes_;
};

}  // namespace

void write_gltf(const ExportModel& model, const std::string& path, bool binary) {
    GltfWriter(model, path, binary).write();
}

}  // namespace gdl
