#include "gdl/viewer/assembly_graph.hpp"

#include "gdl/assembly_scene.hpp"

#include <vector>

namespace gdl::viewer {

AssemblyGraph::AssemblyGraph(Assembly assembly, const Posture& posture,
                             const AssemblySceneOptions& load, BuildOptions build,
                             Diagnostics* diagnostics)
    : assembly_(std::move(assembly)) {
    // The live scene loads the libraries and every part once and maps each
    // frame to its node; every level of each lod is kept (lod_level -1), for
    // the osg::LODs below to switch between.
    AssemblySceneOptions every_level = load;
    every_level.lod_level = -1;
    AssemblyScene live = AssemblyScene::load(assembly_, every_level, diagnostics);
    live.set_posture(posture);
    scene_ = std::make_shared<Scene>(live.scene());

    std::vector<bool> is_frame(scene_->nodes.size(), false);
    for (std::size_t f = 0; f < assembly_.frames.size(); ++f)
        is_frame[std::size_t(live.node_of_frame(int(f)))] = true;
    build.movable = [&](const Scene&, std::uint32_t node) { return bool(is_frame[node]); };
    graph_ = build_scene_graph(scene_, build);

    frames_.resize(assembly_.frames.size());
    for (std::size_t f = 0; f < assembly_.frames.size(); ++f)
        frames_[f] = dynamic_cast<osg::MatrixTransform*>(
            graph_.nodes.at(std::size_t(live.node_of_frame(int(f)))).get());
    // Each lod switch ("FRAME:LOD") holds its levels in order; it becomes an
    // osg::LOD drawing level i between ranges i and i+1.
    for (const LodSwitch& sw : live.lods()) {
        osg::ref_ptr<osg::Group> levels = graph_.nodes.at(sw.node)->asGroup();
        osg::ref_ptr<osg::LOD> switcher = new osg::LOD;
        switcher->setName(levels->getName());
        for (unsigned i = 0; i < levels->getNumChildren(); ++i)
            switcher->addChild(levels->getChild(i), float(sw.ranges[i]), float(sw.ranges[i + 1]));
        frames_[std::size_t(sw.frame)]->replaceChild(levels.get(), switcher.get());
        lods_.push_back(switcher);
    }
}

void pose_frames(const std::vector<osg::ref_ptr<osg::MatrixTransform>>& frames,
                 const Assembly& assembly, const Posture& posture, double numbers_per_unit) {
    for (std::size_t f = 0; f < frames.size(); ++f) {
        Mat4d m = local_transform(assembly, posture, int(f));
        if (numbers_per_unit != 1) m.topRightCorner<3, 1>() *= numbers_per_unit;
        frames[f]->setMatrix(to_osg(m));
    }
}

void AssemblyGraph::set_posture(const Posture& posture) {
    pose_frames(frames_, assembly_, posture);
}

}  // namespace gdl::viewer
