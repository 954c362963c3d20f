#include "gdl/viewer/lod_forcing.hpp"

#include <osg/NodeVisitor>

#include <algorithm>
#include <cfloat>

namespace gdl::viewer {
namespace {

class LodCollector : public osg::NodeVisitor {
public:
    LodCollector() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
    void apply(osg::LOD& lod) override {
        lods.push_back(&lod);
        traverse(lod);
    }
    std::vector<osg::ref_ptr<osg::LOD>> lods;
};

}  // namespace

LodForcing::LodForcing(osg::Node* model) {
    LodCollector c;
    model->accept(c);
    for (auto& l : c.lods) {
        ranges_.push_back(l->getRangeList());
        lods_.push_back(l);
        levels_ = std::max(levels_, int(l->getNumChildren()));
    }
}

std::string LodForcing::set(int level) {
    if (lods_.empty()) return "no levels of detail in this model";
    level_ = level < 0 ? -1 : std::min(level, levels_ - 1);
    for (std::size_t i = 0; i < lods_.size(); ++i) {
        osg::LOD& l = *lods_[i];
        const int pick = std::min(level_, int(l.getNumChildren()) - 1);
        for (unsigned c = 0; c < l.getNumChildren(); ++c) {
            if (level_ < 0)
                l.setRange(c, ranges_[i][c].first, ranges_[i][c].second);
            else
                l.setRange(c, 0.f, int(c) == pick ? FLT_MAX : 0.f);
        }
    }
    return level_ < 0 ? "level of detail: automatic (the file's ranges)"
                      : "level of detail: " + std::to_string(level_) +
                            (level_ == 0 ? " (most detailed)" : "");
}

}  // namespace gdl::viewer
