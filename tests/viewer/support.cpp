#include "support.hpp"

#include "gdl/imageio.hpp"
#include "gdl/viewer/render.hpp"

#include <osgViewer/Viewer>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace gdl::viewer::test {
namespace {

pid_t xvfb_pid = 0;

void stop_xvfb() {
    if (xvfb_pid > 0) {
        ::kill(xvfb_pid, SIGTERM);
        ::waitpid(xvfb_pid, nullptr, 0);
        xvfb_pid = 0;
    }
}

[[noreturn]] void skip(const std::string& why) {
    std::cout << "SKIPPED: " << why << std::endl;
    std::exit(77);
}

// Xvfb writes the display number it took to -displayfd once it is ready.
void start_xvfb() {
    int fds[2];
    if (::pipe(fds) != 0) skip("pipe() failed");
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        const std::string fd = std::to_string(fds[1]);
        ::execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1280x720x24",
                 "-nolisten", "tcp", static_cast<char*>(nullptr));
        std::_Exit(127);
    }
    ::close(fds[1]);
    if (pid < 0) skip("fork() failed");
    char buf[32] = {};
    ssize_t got = 0, n;
    while (got < ssize_t(sizeof buf) - 1 &&
           (n = ::read(fds[0], buf + got, sizeof buf - 1 - size_t(got))) > 0) {
        got += n;
        if (buf[got - 1] == '\n') break;
    }
    ::close(fds[0]);
    if (got <= 0) {
        ::waitpid(pid, nullptr, 0);
        skip(
            "Xvfb could not be started (is the xvfb package installed? tools/setup-deps.sh "
            "installs it)");
    }
    xvfb_pid = pid;
    std::atexit(stop_xvfb);
    const std::string display = ":" + std::string(buf, std::size_t(std::strcspn(buf, "\n")));
    ::setenv("DISPLAY", display.c_str(), 1);
}

}  // namespace

void ensure_display() {
    static bool ready = false;
    if (ready) return;
    start_xvfb();
    try {
        make_context(64, 64, true);
    } catch (const DisplayError& e) {
        skip(std::string("no OpenGL on Xvfb: ") + e.what());
    }
    ready = true;
}

std::size_t differing_pixels(const Image& a, const Image& b, int tolerance) {
    if (a.width != b.width || a.height != b.height || a.components != b.components)
        return std::size_t(std::max(a.width * a.height, b.width * b.height));
    const int w = a.width, h = a.height, c = a.components;
    auto close_to_any = [&](const Image& x, const Image& y, int px, int py) {
        const std::uint8_t* p = &x.pixels[(std::size_t(py) * w + px) * c];
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int qx = px + dx, qy = py + dy;
                if (qx < 0 || qy < 0 || qx >= w || qy >= h) continue;
                const std::uint8_t* q = &y.pixels[(std::size_t(qy) * w + qx) * c];
                bool close = true;
                for (int k = 0; k < c && close; ++k)
                    close = std::abs(int(p[k]) - int(q[k])) <= tolerance;
                if (close) return true;
            }
        return false;
    };
    std::size_t n = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (!close_to_any(a, b, x, y) || !close_to_any(b, a, x, y)) ++n;
    return n;
}

Image shifted(const Image& image, int dx, int dy) {
    Image out = image;
    const int w = image.width, h = image.height, c = image.components;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int sx = std::clamp(x - dx, 0, w - 1), sy = std::clamp(y - dy, 0, h - 1);
            std::copy_n(&image.pixels[(std::size_t(sy) * w + sx) * c], c,
                        &out.pixels[(std::size_t(y) * w + x) * c]);
        }
    return out;
}

Image reference(const std::string& name, const Image& rendered) {
    const std::string path =
        std::string(GDL_SOURCE_DIR) + "/tests/viewer/reference/" + name + ".png";
    const char* update = std::getenv("GDL_UPDATE_REFERENCES");
    if (update && std::string(update) == "1") write_png(rendered, path);
    Image ref = osg_image_reader().read(path);
    return ref;
}

int run(const std::string& command) {
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string quote(const std::string& s) {
    std::string out = "'";
    for (char ch : s) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return out + "'";
}

std::string scratch_dir(const std::string& name) {
    const std::filesystem::path dir =
        std::filesystem::path(GDL_BINARY_DIR) / "tests" / "viewer_scratch" / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

bool realize_for_grabs(osgViewer::Viewer& viewer) {
    osg::Camera* camera = viewer.getCamera();
    const osg::GraphicsContext* gc = camera->getGraphicsContext();
    const GLenum buffer = gc && gc->getTraits()->doubleBuffer ? GL_BACK : GL_FRONT;
    camera->setDrawBuffer(buffer);
    camera->setReadBuffer(buffer);
    viewer.realize();
    if (!viewer.isRealized()) return false;
    viewer.frame();
    return true;
}

void press_key(osgViewer::Viewer& viewer, int key) {
    viewer.getEventQueue()->keyPress(key);
    viewer.getEventQueue()->keyRelease(key);
    viewer.frame();
}

Image grab_frame(osgViewer::Viewer& viewer) {
    osg::ref_ptr<FrameGrab> grab = new FrameGrab;
    viewer.getCamera()->setFinalDrawCallback(grab.get());
    viewer.frame();
    viewer.getCamera()->setFinalDrawCallback(nullptr);
    return grab->take();
}

std::string drawn_text(const Hud& hud, Hud::Block block) {
    const osgText::Text* t = hud.drawn(block);
    return t ? t->getText().createUTF8EncodedString() : std::string();
}

}  // namespace gdl::viewer::test
