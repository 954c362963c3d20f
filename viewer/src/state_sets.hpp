// One osg::StateSet per distinct drawing state of a scene: the NPSGDL2
// state (material, texture, texture environment, texgen) plus what the
// geometry adds (decal layer, vertex colours, lines).
#pragma once

#include "gdl/scene.hpp"
#include "gdl/viewer/scene_graph.hpp"

#include <osg/StateSet>
#include <osg/Texture2D>

#include <map>
#include <tuple>
#include <vector>

namespace gdl::viewer {

struct DrawState {
    std::uint32_t state = 0;        // index into Scene::states
    std::uint32_t decal_layer = 0;  // > 0: drawn over its base by polygon offset
    bool colors = false;            // per-vertex colours replace the diffuse colour (lmcolor)
    bool translucent_colors = false;
    bool lines = false;
    bool operator<(const DrawState& o) const {
        return std::tie(state, decal_layer, colors, translucent_colors, lines) <
               std::tie(o.state, o.decal_layer, o.colors, o.translucent_colors, o.lines);
    }
};

class StateSets {
public:
    StateSets(const Scene& scene, const BuildOptions& options) : scene_(scene), options_(options) {}
    osg::StateSet* get(const DrawState& key);
    std::size_t size() const { return made_.size(); }
    // The material's diffuse colour and alpha: the colour of unlit lines.
    osg::Vec4 line_color(std::uint32_t state) const;

private:
    osg::StateSet* make(const DrawState& key);
    osg::Texture2D* texture(int index);  // null when its image cannot be read

    const Scene& scene_;
    const BuildOptions& options_;
    std::map<DrawState, osg::ref_ptr<osg::StateSet>> made_;
    std::map<int, osg::ref_ptr<osg::Texture2D>> textures_;
    std::vector<int> unreadable_;
};

}  // namespace gdl::viewer
