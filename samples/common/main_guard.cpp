// reportFailure and runMain.
#include "hatch/samples/main_guard.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>

namespace hatch::samples {

int reportFailure(const char* program, const Failure& failure) {
    std::string message = failure.message;
    std::replace(message.begin(), message.end(), '\n', ' ');
    std::fprintf(stderr, "%s: error: %s\n", program, message.c_str());
    return failure.exitCode;
}

int runMain(const char* program, int argc, char** argv,
            const std::function<int(const std::vector<std::string_view>& args)>& run) {
    try {
        return run(std::vector<std::string_view>(argv + 1, argv + argc));
    } catch (const std::exception& e) {
        return reportFailure(program, runtimeError(std::string("internal error: ") + e.what()));
    } catch (...) {
        return reportFailure(program, runtimeError("internal error"));
    }
}

} // namespace hatch::samples
