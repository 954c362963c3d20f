#include "gdl/viewer/assembly_graph.hpp"

#include <unordered_map>

namespace gdl::viewer {

AssemblyGraph::AssemblyGraph(Assembly assembly, const Posture& posture,
                             const AssemblySceneOptions& load, BuildOptions build,
                             Diagnostics* diagnostics)
    : assembly_(std::move(assembly)) {
    // TODO(issue 9): take the live AssemblyScene (one load, frames mapped to
    // nodes) when it lands; build_scene is called once here, so the cost is
    // the same, only the name lookups below go.
    AssemblySceneOptions every_level = load;
    every_level.lod_level = -1;
    scene_ = std::make_shared<Scene>(build_scene(assembly_, posture, every_level, diagnostics));

    // build_scene names each frame's node after the frame and gives it the
    // assembly file; part copies carry their own file.
    const auto assembly_file = std::uint32_t(scene_->files.size() - 1);
    std::unordered_map<std::string, std::uint32_t> by_name;
    for (std::uint32_t i = 0; i < scene_->nodes.size(); ++i)
        if (scene_->nodes[i].file == assembly_file) by_name.emplace(scene_->nodes[i].name, i);
    build.movable = [&](const Scene&, std::uint32_t node) {
        return scene_->nodes[node].file == assembly_file &&
               assembly_.find_frame(scene_->nodes[node].name) >= 0;
    };
    graph_ = build_scene_graph(scene_, build);

    frames_.resize(assembly_.frames.size());
    for (std::size_t f = 0; f < assembly_.frames.size(); ++f) {
        const AssemblyFrame& frame = assembly_.frames[f];
        frames_[f] =
            dynamic_cast<osg::MatrixTransform*>(graph_.nodes.at(by_name.at(frame.name)).get());
        // Each lod's group ("FRAME:LOD") holds its levels in order; it becomes
        // an osg::LOD drawing level i between ranges i and i+1.
        for (int d : frame.lods) {
            const AssemblyLod& lod = assembly_.lods[std::size_t(d)];
            osg::ref_ptr<osg::Group> levels =
                graph_.nodes.at(by_name.at(frame.name + ":" + lod.name));
            osg::ref_ptr<osg::LOD> switcher = new osg::LOD;
            switcher->setName(levels->getName());
            for (unsigned i = 0; i < levels->getNumChildren(); ++i)
                switcher->addChild(levels->getChild(i), float(lod.ranges[i]),
                                   float(lod.ranges[i + 1]));
            frames_[f]->replaceChild(levels.get(), switcher.get());
            lods_.push_back(switcher);
        }
    }
}

void AssemblyGraph::set_posture(const Posture& posture) {
    for (std::size_t f = 0; f < frames_.size(); ++f)
        frames_[f]->setMatrix(to_osg(local_transform(assembly_, posture, int(f))));
}

}  // namespace gdl::viewer
