// osgdb_gdl: an osgDB ReaderWriter for NPSGDL2 (.gdl) and assemblies
// (.assembly), so that every OSG program reads them: osgviewer model.gdl,
// osgconv model.gdl model.osgb. It calls the same loader and builder as
// gdlview (gdl_viewer), with the PrimitiveMaps left off (nothing serializes
// them) and every assembly in its rest posture.
//
// Options (-O "..." for osgviewer and osgconv, or osgDB::Options), separated
// by spaces:
//   library=FILE[;FILE...]   definition files loaded before a .gdl (repeatable)
//   include=DIR[;DIR...]     directories searched for units and textures
//   keep-order               the 1994 grouping: a new group at every state change
#include "gdl/viewer/model_loader.hpp"

#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>
#include <osgDB/Registry>

#include <sstream>

namespace {

std::vector<std::string> split_list(const std::string& s) {
    std::vector<std::string> out;
    std::string item;
    std::istringstream in(s);
    while (std::getline(in, item, ';'))
        if (!item.empty()) out.push_back(item);
    return out;
}

class ReaderWriterGdl : public osgDB::ReaderWriter {
public:
    ReaderWriterGdl() {
        supportsExtension("gdl", "NPSGDL2 model (Naval Postgraduate School, 1990s)");
        supportsExtension("assembly", "NPSGDL2 articulated assembly (docs/assembly.md)");
        supportsOption("library=FILE[;FILE...]", "Definition files loaded before each .gdl");
        supportsOption("include=DIR[;DIR...]", "Directories searched for units and textures");
        supportsOption("keep-order", "The 1994 grouping: a new group at every state change");
    }
    const char* className() const override { return "NPSGDL2 reader"; }

    // osgconv asks for an object first.
    ReadResult readObject(const std::string& name, const Options* options) const override {
        return readNode(name, options);
    }

    ReadResult readNode(const std::string& name, const Options* options) const override {
        const std::string ext = osgDB::getLowerCaseFileExtension(name);
        if (!acceptsExtension(ext)) return ReadResult::FILE_NOT_HANDLED;
        const std::string path = osgDB::findDataFile(name, options);
        if (path.empty()) return ReadResult::FILE_NOT_FOUND;

        gdl::viewer::ModelSources sources;
        sources.build.pick_maps = false;
        if (options) {
            std::istringstream in(options->getOptionString());
            std::string token;
            while (in >> token) {
                if (token.rfind("library=", 0) == 0) {
                    for (auto& f : split_list(token.substr(8))) sources.libraries.push_back(f);
                } else if (token.rfind("include=", 0) == 0) {
                    for (auto& d : split_list(token.substr(8))) sources.include_dirs.push_back(d);
                } else if (token == "keep-order") {
                    sources.build.merge_groups = false;
                }
            }
        }
        gdl::Diagnostics diagnostics;
        diagnostics.on_report = [](const gdl::Diagnostic& d) {
            OSG_WARN << gdl::format(d) << std::endl;
        };
        try {
            gdl::viewer::LoadedModel m = gdl::viewer::load_model(path, sources, &diagnostics);
            return m.node.release();
        } catch (const std::exception& e) {
            // The diagnostic (file:line:col, the line, a caret) is the message.
            OSG_WARN << e.what() << std::endl;
            return ReadResult(std::string(e.what()));
        }
    }
};

}  // namespace

REGISTER_OSGPLUGIN(gdl, ReaderWriterGdl)
