// hatch-test-xdnd-drop WINDOW X Y FILE...: drops FILEs on X window WINDOW at (X, Y) of the
// screen as a file manager does, by the XDND protocol (version 5): a source window of its own
// owns the XdndSelection; XdndEnter offers text/uri-list, XdndPosition waits for the target's
// XdndStatus, XdndDrop follows, the target's request for the selection is answered with the
// files' file:// URIs, and the target's XdndFinished ends it. Exit 0 when the target accepted
// the drop, 1 when it refused or a step timed out (10 s each), 2 on bad arguments. For the
// ViewerInput tests (hatch-viewer's glfwSetDropCallback); not part of the product.
#include <X11/Xatom.h>
#include <X11/Xlib.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

namespace {

constexpr long kVersion = 5;
constexpr auto kStepTimeout = std::chrono::seconds(10);

struct Atoms {
    Atom aware, enter, position, status, drop, finished, selection, actionCopy, uriList;
    explicit Atoms(Display* d)
        : aware(XInternAtom(d, "XdndAware", False)), enter(XInternAtom(d, "XdndEnter", False)),
          position(XInternAtom(d, "XdndPosition", False)),
          status(XInternAtom(d, "XdndStatus", False)), drop(XInternAtom(d, "XdndDrop", False)),
          finished(XInternAtom(d, "XdndFinished", False)),
          selection(XInternAtom(d, "XdndSelection", False)),
          actionCopy(XInternAtom(d, "XdndActionCopy", False)),
          uriList(XInternAtom(d, "text/uri-list", False)) {}
};

void sendMessage(Display* d, Window target, Atom type, const long (&data)[5]) {
    XEvent event{};
    event.xclient.type = ClientMessage;
    event.xclient.display = d;
    event.xclient.window = target;
    event.xclient.message_type = type;
    event.xclient.format = 32;
    for (int i = 0; i < 5; ++i)
        event.xclient.data.l[i] = data[i];
    XSendEvent(d, target, False, NoEventMask, &event);
    XFlush(d);
}

/// "file://" + the path, its bytes outside the unreserved set and '/' percent-encoded.
std::string fileUri(const std::string& path) {
    std::string uri = "file://";
    for (unsigned char c : path) {
        if (std::isalnum(c) || std::strchr("/-._~", c) != nullptr) {
            uri += char(c);
        } else {
            char escaped[4];
            std::snprintf(escaped, sizeof escaped, "%%%02X", c);
            uri += escaped;
        }
    }
    return uri;
}

/// Answers a request for the selection with `uris` (or refuses another target type).
void answer(Display* d, const XSelectionRequestEvent& request, const Atoms& atoms,
            const std::string& uris) {
    XEvent reply{};
    reply.xselection.type = SelectionNotify;
    reply.xselection.display = d;
    reply.xselection.requestor = request.requestor;
    reply.xselection.selection = request.selection;
    reply.xselection.target = request.target;
    reply.xselection.time = request.time;
    reply.xselection.property = None;
    if (request.target == atoms.uriList && request.property != None) {
        XChangeProperty(d, request.requestor, request.property, atoms.uriList, 8, PropModeReplace,
                        reinterpret_cast<const unsigned char*>(uris.data()), int(uris.size()));
        reply.xselection.property = request.property;
    }
    XSendEvent(d, request.requestor, False, NoEventMask, &reply);
    XFlush(d);
}

/// Waits for a ClientMessage of `type` to `source`, answering selection requests meanwhile.
bool waitFor(Display* d, Window source, Atom type, const Atoms& atoms, const std::string& uris,
             XClientMessageEvent& message) {
    const auto end = std::chrono::steady_clock::now() + kStepTimeout;
    while (std::chrono::steady_clock::now() < end) {
        while (XPending(d) > 0) {
            XEvent event;
            XNextEvent(d, &event);
            if (event.type == SelectionRequest)
                answer(d, event.xselectionrequest, atoms, uris);
            else if (event.type == ClientMessage && event.xclient.window == source &&
                     event.xclient.message_type == type) {
                message = event.xclient;
                return true;
            }
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 5) {
        std::fprintf(stderr, "usage: %s WINDOW X Y FILE...\n", argv[0]);
        return 2;
    }
    const Window target = Window(std::strtoul(argv[1], nullptr, 0));
    const long x = std::strtol(argv[2], nullptr, 10), y = std::strtol(argv[3], nullptr, 10);
    std::string uris;
    for (int i = 4; i < argc; ++i)
        uris += fileUri(argv[i]) + "\r\n";
    Display* d = XOpenDisplay(nullptr);
    if (d == nullptr) {
        std::fprintf(stderr, "no X display\n");
        return 1;
    }
    const Atoms atoms(d);
    const Window source = XCreateSimpleWindow(d, DefaultRootWindow(d), 0, 0, 1, 1, 0, 0, 0);
    XSetSelectionOwner(d, atoms.selection, source, CurrentTime);
    const long typeListInline = 0; // bit 0 clear: the types are the message's (up to three)
    sendMessage(d, target, atoms.enter,
                {long(source), kVersion << 24 | typeListInline, long(atoms.uriList), 0, 0});
    sendMessage(
        d, target, atoms.position,
        {long(source), 0, (x & 0xffff) << 16 | (y & 0xffff), CurrentTime, long(atoms.actionCopy)});
    XClientMessageEvent status{};
    if (!waitFor(d, source, atoms.status, atoms, uris, status)) {
        std::fprintf(stderr, "no XdndStatus from the target\n");
        return 1;
    }
    if ((status.data.l[1] & 1) == 0) {
        std::fprintf(stderr, "the target does not accept the drop here\n");
        return 1;
    }
    sendMessage(d, target, atoms.drop, {long(source), 0, CurrentTime, 0, 0});
    XClientMessageEvent finished{};
    if (!waitFor(d, source, atoms.finished, atoms, uris, finished)) {
        std::fprintf(stderr, "no XdndFinished from the target\n");
        return 1;
    }
    // The protocol's "accepted" is bit 0 of data.l[1]; GLFW 3.3 sends there the number of bytes
    // of URIs it read (0: none), so anything but 0 is taken as accepted.
    const bool accepted = finished.data.l[1] != 0;
    XDestroyWindow(d, source);
    XCloseDisplay(d);
    if (!accepted)
        std::fprintf(stderr, "the target refused the drop\n");
    return accepted ? 0 : 1;
}
