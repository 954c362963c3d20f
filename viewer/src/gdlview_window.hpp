// gdlview's interactive window (the keys of gdlview_keys()).
#pragma once

#include "gdl/viewer/gdlview.hpp"

#include <osg/Group>

namespace gdl::viewer {

// Opens the window on $DISPLAY and runs until Esc. Throws DisplayError.
int run_window(osg::Group* models_root, std::vector<LoadedModel>& models, const GdlviewSettings&);

}  // namespace gdl::viewer
