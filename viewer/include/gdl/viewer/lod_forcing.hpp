// Every osg::LOD under a model forced to one level, or given its own ranges
// back: gdlview's `d` key, aquasim's `l` key and --lod.
#pragma once

#include <osg/LOD>
#include <osg/Node>

#include <string>
#include <vector>

namespace gdl::viewer {

class LodForcing {
public:
    LodForcing() = default;
    explicit LodForcing(osg::Node* model);

    // -1: automatic (the file's ranges); k: level k at every distance,
    // clamped per LOD to its last level. Returns a label for the HUD.
    std::string set(int level);
    // Automatic, then each level in turn, then automatic again.
    std::string next() { return set(level_ + 1 >= levels_ ? -1 : level_ + 1); }
    int level() const { return level_; }

private:
    std::vector<osg::ref_ptr<osg::LOD>> lods_;
    std::vector<osg::LOD::RangeList> ranges_;
    int levels_ = 0, level_ = -1;
};

}  // namespace gdl::viewer
