// hatch-viewer driven by real X input: an Xvfb server of the test's own, the viewer running
// interactively on it (no --frames), and xdotool's XTEST key presses and clicks. F12 writes a
// screenshot; Ctrl+Q closes the window; the unsaved-changes question, asked when a scene is
// opened over edits or the window closes, honours its answer. The screen itself is read back
// from Xvfb's framebuffer file (-fbdir, an XWD image), so the test finds the question's buttons
// where the viewer drew them and checks what the window shows. Every step has a deadline; the
// viewer must exit by itself (Ctrl+Q) with status 0 and nothing on stderr (validation on).
#include "image_compare.hpp"
#include "process_runner.hpp"
#include "test_paths.hpp"
#include "viewer_images.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

using hatch::test::changedFraction;
using hatch::test::contains;
using hatch::test::crop;
using hatch::test::inkOf;
using hatch::test::Rgb8;
using hatch::test::RunResult;
using hatch::test::tryReadRgb;
using hatch::test::writeText;
using Clock = std::chrono::steady_clock;

constexpr const char* kXvfb = "/usr/bin/Xvfb";
constexpr const char* kXdotool = "/usr/bin/xdotool";
constexpr int kScreenWidth = 800, kScreenHeight = 600;
constexpr int kWidth = 640, kHeight = 480; // the window: the question fits in it
const std::vector<std::string> kSmallSpec = {"--tone-count",  "6", "--finest-size", "64",
                                             "--level-count", "3", "--candidates",  "32"};

std::string xdndDropBinary() {
#ifdef HATCH_XDND_DROP_EXE
    return HATCH_XDND_DROP_EXE;
#else
    return {};
#endif
}

std::string viewerBinary() {
#ifdef HATCH_VIEWER_EXE
    return HATCH_VIEWER_EXE;
#else
    return {};
#endif
}

uint32_t bigEndian(const std::vector<uint8_t>& bytes, size_t at) {
    return uint32_t(bytes[at]) << 24 | uint32_t(bytes[at + 1]) << 16 |
           uint32_t(bytes[at + 2]) << 8 | uint32_t(bytes[at + 3]);
}

/// Xvfb's screen as it is now: its -fbdir file, an XWD image (big-endian header of 25 words,
/// the window name, the colour map, then 32-bit pixels with masks for red, green and blue).
Rgb8 readScreen(const std::string& xwdFile) {
    std::ifstream in(xwdFile, std::ios::binary);
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                     std::istreambuf_iterator<char>());
    Rgb8 screen;
    if (bytes.size() < 100) {
        ADD_FAILURE() << "no screen in " << xwdFile;
        return screen;
    }
    const uint32_t headerSize = bigEndian(bytes, 0), width = bigEndian(bytes, 16),
                   height = bigEndian(bytes, 20), byteOrder = bigEndian(bytes, 28),
                   bitsPerPixel = bigEndian(bytes, 44), bytesPerLine = bigEndian(bytes, 48),
                   redMask = bigEndian(bytes, 56), greenMask = bigEndian(bytes, 60),
                   blueMask = bigEndian(bytes, 64), colors = bigEndian(bytes, 76);
    const size_t start = size_t(headerSize) + size_t(colors) * 12;
    if (bitsPerPixel != 32 || bytes.size() < start + size_t(bytesPerLine) * height) {
        ADD_FAILURE() << "unexpected XWD screen: " << bitsPerPixel << " bits a pixel";
        return screen;
    }
    const auto channel = [](uint32_t pixel, uint32_t mask) {
        int shift = 0;
        while (mask != 0 && (mask & 1u) == 0) {
            mask >>= 1;
            ++shift;
        }
        return uint8_t((pixel >> shift) & 0xffu);
    };
    screen.width = width;
    screen.height = height;
    screen.pixels.reserve(size_t(width) * height * 3);
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const size_t p = start + size_t(y) * bytesPerLine + size_t(x) * 4;
            const uint32_t pixel = byteOrder == 0 // LSBFirst
                                       ? uint32_t(bytes[p]) | uint32_t(bytes[p + 1]) << 8 |
                                             uint32_t(bytes[p + 2]) << 16 |
                                             uint32_t(bytes[p + 3]) << 24
                                       : bigEndian(bytes, p);
            screen.pixels.push_back(channel(pixel, redMask));
            screen.pixels.push_back(channel(pixel, greenMask));
            screen.pixels.push_back(channel(pixel, blueMask));
        }
    return screen;
}

/// Centres of Dear ImGui's buttons (dark style, not hovered) on a popup: the runs of the
/// button colour along the row three pixels below the buttons' top edge (above their text),
/// left to right, in window coordinates.
struct Point {
    int x = 0, y = 0;
};
std::vector<Point> findButtons(const Rgb8& window) {
    // ImGuiCol_Button (0.26, 0.59, 0.98, 0.40) over the opaque popup background (0.08).
    const auto isButton = [&](int x, int y) {
        const uint8_t* p = window.at(x, y);
        return std::abs(p[0] - 39) <= 4 && std::abs(p[1] - 72) <= 4 && std::abs(p[2] - 112) <= 4;
    };
    const int width = int(window.width), height = int(window.height);
    for (int y = 0; y + 3 < height; ++y) {
        int count = 0;
        for (int x = 0; x < width; ++x)
            count += isButton(x, y) ? 1 : 0;
        if (count < 60)
            continue;
        std::vector<Point> centres;
        const int row = y + 2;
        for (int x = 0; x < width;) {
            if (!isButton(x, row)) {
                ++x;
                continue;
            }
            const int from = x;
            while (x < width && isButton(x, row))
                ++x;
            if (x - from >= 20)
                centres.push_back({(from + x) / 2, y + 9});
        }
        return centres;
    }
    return {};
}

/// The File menu as Dear ImGui 1.86 draws it (dark style) under the menu bar, in window
/// coordinates: the centre of its path field and of each item below it, top to bottom. Its
/// rows are those where the popup's background shows just inside its left border; the field
/// is the run of rows of the frame colour, an item a run of rows with white text. Nothing
/// found while the menu is closed (the scene, not the popup, is under the menu bar).
struct MenuLayout {
    std::optional<Point> field;
    std::vector<Point> items;
};
MenuLayout findFileMenu(const Rgb8& window) {
    const auto near = [&](int x, int y, int r, int g, int b, int tolerance) {
        const uint8_t* p = window.at(x, y);
        return std::abs(p[0] - r) <= tolerance && std::abs(p[1] - g) <= tolerance &&
               std::abs(p[2] - b) <= tolerance;
    };
    constexpr int kPopupTop = 20, kTextFrom = 10, kTextTo = 200; // under the bar and border
    MenuLayout menu;
    int runStart = -1;
    bool runIsField = false;
    const auto endRun = [&](int y) {
        if (runStart < 0)
            return;
        const Point centre{60, (runStart + y - 1) / 2};
        if (runIsField)
            menu.field = centre;
        else if (menu.field) // the items are below the field
            menu.items.push_back(centre);
        runStart = -1;
    };
    for (int y = kPopupTop; y < int(window.height) && near(6, y, 20, 20, 20, 6); ++y) {
        int frame = 0, text = 0;
        for (int x = kTextFrom; x < kTextTo; ++x) {
            // ImGuiCol_FrameBg (0.16, 0.29, 0.48, 0.54) over the popup's background.
            frame += near(x, y, 31, 49, 75, 6) ? 1 : 0;
            const uint8_t* p = window.at(x, y);
            text += std::min({p[0], p[1], p[2]}) >= 150 ? 1 : 0;
        }
        // A row through the field has the frame colour between the letters typed into it.
        const bool isField = frame >= 30, isText = text > 0 && !isField;
        if (runStart >= 0 && (isField != runIsField || (!isField && !isText)))
            endRun(y);
        if (runStart < 0 && (isField || isText)) {
            runStart = y;
            runIsField = isField;
        }
    }
    endRun(int(window.height));
    return menu;
}

/// A child process of the test: started with posix_spawn, its stdout and stderr in files.
class Child {
public:
    Child() = default;
    Child(const Child&) = delete;
    Child& operator=(const Child&) = delete;
    ~Child() { stop(); }

    /// `passFd` >= 0: the child gets it as its fd 3 (Xvfb's -displayfd).
    void start(const std::vector<std::string>& argv, const std::string& folder,
               const std::string& out, const std::string& err, int passFd = -1) {
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        if (passFd >= 0)
            posix_spawn_file_actions_adddup2(&actions, passFd, 3);
        posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
        posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                         0644);
        posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                         0644);
        if (!folder.empty())
            posix_spawn_file_actions_addchdir_np(&actions, folder.c_str());
        std::vector<char*> args;
        for (const std::string& arg : argv)
            args.push_back(const_cast<char*>(arg.c_str()));
        args.push_back(nullptr);
        const int failed =
            posix_spawn(&pid_, argv[0].c_str(), &actions, nullptr, args.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        if (failed != 0) {
            pid_ = -1;
            ADD_FAILURE() << "cannot start " << argv[0];
        }
    }
    /// The exit status once it has ended within `seconds`; else nothing (it still runs).
    std::optional<int> wait(double seconds) {
        const Clock::time_point end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                         std::chrono::duration<double>(seconds));
        while (pid_ > 0) {
            int status = 0;
            const pid_t done = waitpid(pid_, &status, WNOHANG);
            if (done == pid_) {
                pid_ = -1;
                return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
            }
            if (Clock::now() > end)
                return std::nullopt;
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        return std::nullopt;
    }
    void stop() {
        if (pid_ <= 0)
            return;
        kill(pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
        pid_ = -1;
    }
    bool running() const { return pid_ > 0; }

private:
    pid_t pid_ = -1;
};

std::string fileText(const std::string& path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class ViewerInput : public ::testing::Test {
protected:
    void SetUp() override {
        if (viewerBinary().empty())
            GTEST_SKIP() << "hatch-viewer is not built (needs libimgui-dev and libglfw3-dev)";
        if (!std::filesystem::exists(kXvfb) || !std::filesystem::exists(kXdotool))
            GTEST_SKIP() << "Xvfb or xdotool is not installed (apt-get install xvfb xdotool)";
        scratch_ = hatch::test::scratchDir(
            std::string("viewer_input_") +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        const std::string runtime = scratch_ + "/xdg";
        std::filesystem::create_directories(runtime);
        ::chmod(runtime.c_str(), 0700);
        ::setenv("XDG_RUNTIME_DIR", runtime.c_str(), 1);
        ::setenv("HATCH_CACHE_DIR", (hatch::test::binaryDir() + "/viewer-test-cache").c_str(), 1);
        startServer();
    }
    void TearDown() override {
        viewer_.stop();
        server_.stop();
    }

    /// Xvfb on a display it chooses itself (-displayfd: no race with other tests' servers),
    /// its screen in a file (-fbdir).
    void startServer() {
        const std::string fb = scratch_ + "/fb";
        std::filesystem::create_directories(fb);
        int fds[2];
        ASSERT_EQ(pipe(fds), 0);
        server_.start({kXvfb, "-displayfd", "3", "-screen", "0",
                       std::to_string(kScreenWidth) + "x" + std::to_string(kScreenHeight) + "x24",
                       "-fbdir", fb, "-nolisten", "tcp"},
                      "", scratch_ + "/xvfb.out", scratch_ + "/xvfb.err", fds[1]);
        close(fds[1]);
        std::string number;
        char c = 0;
        while (read(fds[0], &c, 1) == 1 && c != '\n') // at EOF (Xvfb failed) it stays short
            number += c;
        close(fds[0]);
        ASSERT_FALSE(number.empty())
            << "no Xvfb server started: " << fileText(scratch_ + "/xvfb.err");
        display_ = ":" + number;
        ::setenv("DISPLAY", display_.c_str(), 1);
        screenFile_ = fb + "/Xvfb_screen0";
        ASSERT_EQ(xdotool({"getmouselocation"}).exitCode, 0) << "Xvfb on " << display_;
    }

    RunResult xdotool(const std::vector<std::string>& args, double seconds = 30) {
        hatch::test::RunOptions options;
        options.timeoutSeconds = seconds;
        return hatch::test::runProgram(kXdotool, args, options);
    }
    void expectXdotool(const std::vector<std::string>& args) {
        const RunResult run = xdotool(args);
        EXPECT_EQ(run.exitCode, 0) << "xdotool " << args.front() << ": " << run.err;
    }

    std::vector<std::string> viewerArgs(const std::vector<std::string>& extra) const {
        std::vector<std::string> args = {
            viewerBinary(), "--validation",         "--device", "lavapipe",
            "--width",      std::to_string(kWidth), "--height", std::to_string(kHeight)};
        args.insert(args.end(), kSmallSpec.begin(), kSmallSpec.end());
        args.insert(args.end(), extra.begin(), extra.end());
        return args;
    }

    /// Starts the viewer interactively in the scratch folder, waits for its window, gives it
    /// the keyboard focus and returns its position on the screen.
    Point startViewer(const std::vector<std::string>& extra) {
        viewer_.start(viewerArgs(extra), scratch_, path("viewer.out"), path("viewer.err"));
        // Searched again until a window is found: in CI one `xdotool search --sync` exited 1
        // within seconds, with nothing on the viewer's stderr, and the rest of the test went
        // on to pass. The window list, not the status, decides.
        std::vector<std::string> found;
        std::string searchErrors;
        const Clock::time_point end = Clock::now() + std::chrono::seconds(120);
        while (found.empty() && Clock::now() < end) {
            const RunResult search =
                xdotool({"search", "--onlyvisible", "--name", "^hatch-viewer$"}, 30);
            found = hatch::test::lines(search.out);
            if (found.empty()) {
                searchErrors = search.err;
                std::this_thread::sleep_for(std::chrono::milliseconds(200));
            }
        }
        EXPECT_FALSE(found.empty())
            << "no window: " << searchErrors << " / " << fileText(path("viewer.err"));
        window_ = found.empty() ? "" : found[0];
        expectXdotool({"windowfocus", "--sync", window_});
        const RunResult geometry = xdotool({"getwindowgeometry", "--shell", window_});
        Point at;
        for (const std::string& line : hatch::test::lines(geometry.out)) {
            if (line.rfind("X=", 0) == 0)
                at.x = std::atoi(line.c_str() + 2);
            if (line.rfind("Y=", 0) == 0)
                at.y = std::atoi(line.c_str() + 2);
        }
        return at;
    }

    /// The viewer's window as the screen shows it now.
    Rgb8 windowOnScreen(Point at) const {
        const Rgb8 screen = readScreen(screenFile_);
        if (int(screen.width) < at.x + kWidth || int(screen.height) < at.y + kHeight) {
            ADD_FAILURE() << "the window is not on the screen";
            return {};
        }
        return crop(screen, at.x, at.y, kWidth, kHeight);
    }

    /// Waits until `check` holds for the window on the screen (each 100 ms, up to `seconds`).
    template <class Check> bool waitForScreen(Point at, Check check, double seconds = 60) {
        const Clock::time_point end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                         std::chrono::duration<double>(seconds));
        while (Clock::now() < end) {
            if (check(windowOnScreen(at)))
                return true;
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        return false;
    }

    /// The PNG once it can be read whole, within a minute.
    std::optional<Rgb8> waitForPng(const std::string& file) {
        const Clock::time_point end = Clock::now() + std::chrono::seconds(60);
        while (Clock::now() < end) {
            if (auto image = tryReadRgb(file))
                return image;
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        return std::nullopt;
    }

    /// Presses `keys` (xdotool's names, "F12", "ctrl+q"), holds them for 1.5 s and lets go:
    /// Dear ImGui 1.86 sees a key only if it is down when a frame starts, so a press and
    /// release between two frames (xdotool key) is missed. Frames take up to a few hundred
    /// milliseconds here when two of these tests run at once on lavapipe (300 ms was missed).
    void pressKeys(const std::string& keys) {
        expectXdotool({"keydown", keys});
        std::this_thread::sleep_for(std::chrono::milliseconds(1500));
        expectXdotool({"keyup", keys});
    }

    /// The pointer off the window, in the screen's corner: Xvfb draws it into its framebuffer,
    /// and over a button it would change the button's colour (hovered).
    void pointerAway() {
        expectXdotool(
            {"mousemove", std::to_string(kScreenWidth - 4), std::to_string(kScreenHeight - 4)});
    }

    /// Moves the pointer to `at` in the window, lets a frame see it there, clicks (holding the
    /// button 300 ms, as pressKeys does), and moves it away.
    void clickAt(Point at) {
        expectXdotool(
            {"mousemove", "--window", window_, std::to_string(at.x), std::to_string(at.y)});
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
        expectXdotool({"mousedown", "1"});
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        expectXdotool({"mouseup", "1"});
        std::this_thread::sleep_for(std::chrono::milliseconds(500)); // a frame sees it let go
        pointerAway();
    }

    /// Ctrl+Q, then the viewer's exit within a minute: status 0, no message (validation on).
    void quitAndExpectCleanExit() {
        pressKeys("ctrl+q");
        expectCleanExit();
    }
    void expectCleanExit() {
        const std::optional<int> status = viewer_.wait(60);
        ASSERT_TRUE(status) << "the viewer did not exit";
        EXPECT_EQ(*status, 0) << fileText(path("viewer.err"));
        EXPECT_EQ(fileText(path("viewer.err")), "");
    }

    /// The viewer's own picture of the same scene and script: --frames 3 --screenshot.
    Rgb8 reference(const std::vector<std::string>& extra) {
        std::vector<std::string> args = viewerArgs(extra);
        args.insert(args.end(), {"--frames", "3", "--screenshot", path("reference.png")});
        const RunResult run = hatch::test::runProgram(
            args.front(), std::vector<std::string>(args.begin() + 1, args.end()));
        EXPECT_EQ(run.exitCode, 0) << run.err;
        return tryReadRgb(path("reference.png")).value_or(Rgb8{});
    }

    /// Writes `window` into the scratch folder as `name`, for the reader of a failure.
    std::string keepScreen(const Rgb8& window, const std::string& name) const {
        hatch::test::RgbaImage image{window.width, window.height, {}};
        for (size_t i = 0; i + 2 < window.pixels.size(); i += 3)
            image.pixels.insert(image.pixels.end(), {window.pixels[i], window.pixels[i + 1],
                                                     window.pixels[i + 2], 255});
        hatch::test::writePng(image, path(name));
        return path(name);
    }

    /// Clicks "File" on the menu bar and waits for its items (Open scene, Open model, Save
    /// scene, Run script, Start recording, Stop recording, Screenshot) under its path field.
    MenuLayout openFileMenu(Point at) {
        // The menu bar (ImGuiCol_MenuBarBg, 0.14) is drawn once the first frames are; its text
        // ("File", "(modified)", "recording") covers the rest of the row.
        const auto menuBar = [](const Rgb8& w) {
            int bar = 0;
            for (int x = 0; x < int(w.width); ++x)
                bar += std::abs(w.at(x, 9)[0] - 36) <= 4 ? 1 : 0;
            return bar >= int(w.width) / 2;
        };
        EXPECT_TRUE(waitForScreen(at, menuBar))
            << "no menu bar on the screen: " << fileText(path("viewer.err"));
        MenuLayout menu;
        const auto found = [&](const Rgb8& w) {
            menu = findFileMenu(w);
            return menu.field && menu.items.size() == 7;
        };
        for (int tries = 0; tries < 3 && !found(windowOnScreen(at)); ++tries) {
            clickAt({25, 9}); // "File"
            if (waitForScreen(at, found, 20))
                return menu;
        }
        const Rgb8 shown = windowOnScreen(at);
        EXPECT_TRUE(found(shown)) << "no File menu with a path field and seven items on the "
                                     "screen (found "
                                  << menu.items.size() << "; the screen is in "
                                  << keepScreen(shown, "no_file_menu.png") << ")";
        return menu;
    }
    /// Opens the File menu, replaces the text of its path field by `text` (typed, as a user
    /// types it: Ctrl+A selects what was there) and clicks item `item`.
    void fileMenu(Point at, const std::string& text, size_t item) {
        const MenuLayout menu = openFileMenu(at);
        if (!menu.field || menu.items.size() <= item)
            return;
        if (!text.empty()) {
            clickAt(*menu.field);
            // Ctrl down before A and up after it: A repeating by itself without Ctrl (X's
            // auto-repeat while `keyup ctrl+a` lets Ctrl go first) types an "a".
            expectXdotool({"keydown", "ctrl"});
            pressKeys("a");
            expectXdotool({"keyup", "ctrl"});
            expectXdotool({"type", "--delay", "20", text});
            std::this_thread::sleep_for(std::chrono::milliseconds(500)); // a frame reads it
        }
        clickAt(menu.items[item]);
    }

    std::string path(const std::string& name) const { return scratch_ + "/" + name; }

    /// Drops `file` on the middle of the viewer's window (at `at` on the screen) by XDND, as a
    /// file manager does (tests/xdnd_drop); true when the viewer accepted it.
    bool dropFile(Point at, const std::string& file) {
        const RunResult run =
            hatch::test::runProgram(xdndDropBinary(), {window_, std::to_string(at.x + kWidth / 2),
                                                       std::to_string(at.y + kHeight / 2), file});
        EXPECT_EQ(run.exitCode, 0) << "the drop: " << run.err;
        return run.exitCode == 0;
    }
    /// Waits up to a minute for `part` in the viewer's stdout.
    bool waitForOutput(const std::string& part) {
        const Clock::time_point end = Clock::now() + std::chrono::seconds(60);
        while (Clock::now() < end) {
            if (contains(fileText(path("viewer.out")), part))
                return true;
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        return false;
    }

    std::string scratch_, display_, screenFile_, window_;
    Child server_, viewer_;
};

// F12 writes the next numbered screenshot in the working folder: the frame as presented, the
// picture the screen shows and the one a --frames run writes of the same scene.
TEST_F(ViewerInput, F12WritesTheScreenshotShownOnTheScreen) {
    const Point at = startViewer({"--hide-ui"});
    pointerAway(); // not in the picture on the screen
    // The first frames are drawn once the screen shows strokes.
    ASSERT_TRUE(waitForScreen(at, [](const Rgb8& w) { return inkOf(w) > 0.005; }))
        << fileText(path("viewer.err"));
    pressKeys("F12");
    const std::optional<Rgb8> shot = waitForPng(path("hatch-viewer_0001.png"));
    ASSERT_TRUE(shot) << "F12 wrote no screenshot: " << fileText(path("viewer.err"));
    ASSERT_EQ(shot->width, uint32_t(kWidth));
    ASSERT_EQ(shot->height, uint32_t(kHeight));
    EXPECT_GT(inkOf(*shot), 0.005);
    EXPECT_EQ(changedFraction(*shot, windowOnScreen(at), 0), 0.0) << "the screen shows the shot";
    pressKeys("F12"); // the next free number
    EXPECT_TRUE(waitForPng(path("hatch-viewer_0002.png")));
    quitAndExpectCleanExit();
    EXPECT_EQ(changedFraction(*shot, reference({"--hide-ui"}), 0), 0.0);
}

// Opening a scene over unsaved edits asks; "Cancel" keeps the edited scene, and closing the
// window then asks again, where "Discard changes" lets it close.
TEST_F(ViewerInput, UnsavedChangesQuestionCancelKeepsTheScene) {
    writeText(path("sphere.json"), R"({"objects": [{"mesh": "sphere"}]})");
    writeText(path("edit.txt"),
              "0 set camera distance 5\n5 load scene " + path("sphere.json") + "\n");
    const Point at = startViewer({"--hide-ui", "--script", path("edit.txt")});
    std::vector<Point> buttons;
    ASSERT_TRUE(waitForScreen(at, [&](const Rgb8& w) {
        buttons = findButtons(w);
        return buttons.size() == 3;
    })) << "no question with three buttons on the screen";
    const Rgb8 asked = windowOnScreen(at);
    clickAt(buttons[2]); // Cancel
    ASSERT_TRUE(waitForScreen(at, [](const Rgb8& w) { return findButtons(w).empty(); }))
        << "the question stays";
    pressKeys("F12");
    const std::optional<Rgb8> kept = waitForPng(path("hatch-viewer_0001.png"));
    ASSERT_TRUE(kept);
    // Closing over the edits asks again.
    pressKeys("ctrl+q");
    ASSERT_TRUE(waitForScreen(at, [&](const Rgb8& w) {
        buttons = findButtons(w);
        return buttons.size() == 3;
    })) << "no question before closing";
    EXPECT_TRUE(viewer_.running()) << "the window closed without asking";
    clickAt(buttons[1]); // Discard changes
    expectCleanExit();
    EXPECT_FALSE(contains(fileText(path("viewer.out")), "opened")) << "the sphere was not opened";
    // The kept picture is the edited knot (the script's camera), not the sphere.
    EXPECT_EQ(changedFraction(*kept, reference({"--hide-ui", "--camera-distance", "5"}), 0), 0.0);
    EXPECT_GT(changedFraction(asked, *kept, 8), 0.01) << "the question was on the screen";
}

// "Discard changes" on the same question opens the scene; with nothing unsaved, Ctrl+Q then
// closes the window at once.
TEST_F(ViewerInput, UnsavedChangesQuestionDiscardOpensTheScene) {
    writeText(path("sphere.json"), R"({"objects": [{"mesh": "sphere"}]})");
    writeText(path("edit.txt"),
              "0 set camera distance 5\n5 load scene " + path("sphere.json") + "\n");
    const Point at = startViewer({"--hide-ui", "--script", path("edit.txt")});
    std::vector<Point> buttons;
    ASSERT_TRUE(waitForScreen(at, [&](const Rgb8& w) {
        buttons = findButtons(w);
        return buttons.size() == 3;
    })) << "no question with three buttons on the screen";
    clickAt(buttons[1]); // Discard changes
    ASSERT_TRUE(waitForScreen(at, [](const Rgb8& w) { return findButtons(w).empty(); }));
    pressKeys("F12");
    const std::optional<Rgb8> opened = waitForPng(path("hatch-viewer_0001.png"));
    ASSERT_TRUE(opened);
    quitAndExpectCleanExit();
    EXPECT_TRUE(contains(fileText(path("viewer.out")), "opened " + path("sphere.json")))
        << fileText(path("viewer.out"));
    EXPECT_EQ(changedFraction(*opened, reference({"--hide-ui", "--scene", path("sphere.json")}), 0),
              0.0);
}

// --msaa 4 through a resize: the swapchain, its multisampled colour and depth images and the
// framebuffers are remade at the new size (xdotool windowsize), F12 then writes a picture of
// that size with strokes, the screen shows it, and the run stays validation-clean.
TEST_F(ViewerInput, MsaaSurvivesAResize) {
    const Point at = startViewer({"--hide-ui", "--msaa", "4"});
    pointerAway();
    ASSERT_TRUE(waitForScreen(at, [](const Rgb8& w) { return inkOf(w) > 0.005; }))
        << fileText(path("viewer.err"));
    expectXdotool({"windowsize", "--sync", window_, "400", "300"});
    std::this_thread::sleep_for(std::chrono::seconds(1)); // a frame at the new size
    pressKeys("F12");
    const std::optional<Rgb8> shot = waitForPng(path("hatch-viewer_0001.png"));
    ASSERT_TRUE(shot) << "F12 wrote no screenshot: " << fileText(path("viewer.err"));
    EXPECT_EQ(shot->width, 400u);
    EXPECT_EQ(shot->height, 300u);
    EXPECT_GT(inkOf(*shot), 0.005);
    quitAndExpectCleanExit();
}

// A scene file dropped on the window (XDND, as a file manager drops it: GLFW's drop callback)
// opens: the viewer says so, and F12 then shows what a --frames run of that scene shows.
TEST_F(ViewerInput, DroppedSceneFileOpens) {
    if (xdndDropBinary().empty())
        GTEST_SKIP() << "hatch-test-xdnd-drop is not built (needs libx11-dev)";
    writeText(path("sphere.json"), R"({"objects": [{"mesh": "sphere"}]})");
    const Point at = startViewer({"--hide-ui"});
    ASSERT_TRUE(waitForScreen(at, [](const Rgb8& w) { return inkOf(w) > 0.005; }));
    ASSERT_TRUE(dropFile(at, path("sphere.json")));
    ASSERT_TRUE(waitForOutput("opened " + path("sphere.json"))) << fileText(path("viewer.err"));
    pointerAway();
    pressKeys("F12");
    const std::optional<Rgb8> opened = waitForPng(path("hatch-viewer_0001.png"));
    ASSERT_TRUE(opened);
    quitAndExpectCleanExit();
    EXPECT_EQ(changedFraction(*opened, reference({"--hide-ui", "--scene", path("sphere.json")}), 0),
              0.0);
    EXPECT_GT(changedFraction(*opened, reference({"--hide-ui"}), 0), 0.02)
        << "the comparison can fail: the knot looks different";
}

// A dropped file the viewer cannot open (a model file that is not one) is an error on stderr
// naming it, and the scene stays as it was; a model dropped after it opens.
TEST_F(ViewerInput, DroppedBadFileKeepsTheSceneAndAModelOpens) {
    if (xdndDropBinary().empty())
        GTEST_SKIP() << "hatch-test-xdnd-drop is not built (needs libx11-dev)";
    writeText(path("broken.gltf"), "{ not a glTF file");
    const Point at = startViewer({"--hide-ui"});
    pointerAway();
    ASSERT_TRUE(waitForScreen(at, [](const Rgb8& w) { return inkOf(w) > 0.005; }));
    pressKeys("F12");
    const std::optional<Rgb8> before = waitForPng(path("hatch-viewer_0001.png"));
    ASSERT_TRUE(before);
    ASSERT_TRUE(dropFile(at, path("broken.gltf")));
    const Clock::time_point end = Clock::now() + std::chrono::seconds(60);
    while (Clock::now() < end && !contains(fileText(path("viewer.err")), "broken.gltf"))
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    EXPECT_TRUE(contains(fileText(path("viewer.err")), "drop: ")) << fileText(path("viewer.err"));
    EXPECT_TRUE(contains(fileText(path("viewer.err")), "broken.gltf"))
        << fileText(path("viewer.err"));
    pointerAway();
    pressKeys("F12");
    const std::optional<Rgb8> after = waitForPng(path("hatch-viewer_0002.png"));
    ASSERT_TRUE(after);
    EXPECT_EQ(changedFraction(*before, *after, 0), 0.0) << "the scene stayed";
    const std::string model = hatch::test::dataDir() + "/models/bend.gltf";
    ASSERT_TRUE(dropFile(at, model));
    EXPECT_TRUE(waitForOutput("opened " + model)) << fileText(path("viewer.err"));
    pressKeys("ctrl+q");
    const std::optional<int> status = viewer_.wait(60);
    ASSERT_TRUE(status) << "the viewer did not exit";
    EXPECT_EQ(*status, 0) << fileText(path("viewer.err"));
    EXPECT_FALSE(contains(fileText(path("viewer.err")), "validation"))
        << fileText(path("viewer.err"));
}

// The File menu, by pointer and keyboard: the path typed into its field opens a scene
// ("opened", and the picture is that scene's), "Save scene" writes the scene shown to the path
// typed next, which renders as the opened one, and "Screenshot" writes the next numbered file.
// Saved, the scene has nothing unsaved: Ctrl+Q then closes at once.
TEST_F(ViewerInput, FileMenuOpensAndSavesTheSceneTypedIntoItsPath) {
    writeText(path("sphere.json"), R"({"objects": [{"mesh": "sphere"}]})");
    const Point at = startViewer({});
    fileMenu(at, path("sphere.json"), 0); // Open scene (path)
    ASSERT_TRUE(waitForOutput("opened " + path("sphere.json"))) << fileText(path("viewer.err"));
    fileMenu(at, path("saved.json"), 2); // Save scene (path)
    ASSERT_TRUE(waitForOutput("saved " + path("saved.json"))) << fileText(path("viewer.err"));
    fileMenu(at, "", 6); // Screenshot
    const std::optional<Rgb8> shot = waitForPng(path("hatch-viewer_0001.png"));
    ASSERT_TRUE(shot) << "the menu wrote no screenshot: " << fileText(path("viewer.err"));
    EXPECT_EQ(shot->width, uint32_t(kWidth));
    EXPECT_GT(inkOf(*shot), 0.005);
    quitAndExpectCleanExit();
    const Rgb8 saved = reference({"--hide-ui", "--scene", path("saved.json")});
    EXPECT_EQ(changedFraction(saved, reference({"--hide-ui", "--scene", path("sphere.json")}), 0),
              0.0);
    EXPECT_GT(changedFraction(saved, reference({"--hide-ui"}), 0), 0.02)
        << "the comparison can fail: the knot looks different";
}

// The File menu's other items: "Open model" opens the model file typed, "Run script" runs the
// script file typed (its camera change and its own save are in the file it saves), and "Start
// recording" into the folder typed, then "Stop recording", write the frames and the GIF.
TEST_F(ViewerInput, FileMenuOpensAModelRunsAScriptAndRecords) {
    const std::string model = hatch::test::dataDir() + "/models/bend.gltf";
    writeText(path("script.txt"),
              "0 set camera distance 7.5\n1 save scene " + path("after.json") + "\n");
    const Point at = startViewer({});
    fileMenu(at, model, 1); // Open model (path)
    ASSERT_TRUE(waitForOutput("opened " + model)) << fileText(path("viewer.err"));
    fileMenu(at, path("script.txt"), 3); // Run script (path)
    ASSERT_TRUE(waitForOutput("saved " + path("after.json"))) << fileText(path("viewer.err"));
    const std::string after = fileText(path("after.json"));
    EXPECT_TRUE(contains(after, "bend.gltf")) << after;
    EXPECT_TRUE(contains(after, "7.5")) << after;
    const Clock::time_point recordingFrom = Clock::now();
    fileMenu(at, path("recording"), 4); // Start recording (path: folder)
    fileMenu(at, "", 5);                // Stop recording, some 3 s later
    const double recordingSeconds =
        std::chrono::duration<double>(Clock::now() - recordingFrom).count();
    // Written on a worker thread: the PNGs, then the GIF (some 10 ms a frame at 640×480 here).
    const std::string gif = path("recording/recording.gif");
    const Clock::time_point end = Clock::now() + std::chrono::seconds(300);
    while (Clock::now() < end && !std::filesystem::exists(gif))
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ASSERT_TRUE(std::filesystem::exists(gif)) << fileText(path("viewer.err"));
    EXPECT_EQ(fileText(gif).substr(0, 6), "GIF89a");
    EXPECT_TRUE(waitForOutput("wrote " + gif)) << fileText(path("viewer.out"));
    const std::optional<Rgb8> first = tryReadRgb(path("recording/frame_0000.png"));
    ASSERT_TRUE(first) << "no first frame";
    EXPECT_GT(inkOf(*first), 0.005);
    // Interactive, a frame is taken each 1/fps of wall time (the scene's fps, 10), not each frame
    // drawn (up to 100 a second here): the GIF plays at the speed the window showed.
    size_t frames = 0;
    for (const auto& entry : std::filesystem::directory_iterator(path("recording")))
        frames += entry.path().extension() == ".png" ? 1 : 0;
    EXPECT_GE(frames, 2u);
    EXPECT_LE(double(frames), 10.0 * recordingSeconds + 1.0) << recordingSeconds << " s";
    quitAndExpectCleanExit();
}

} // namespace
