#include "text.h"

#include <atomic>
#include <vector>

namespace lpg {

namespace {
std::atomic<TranslateHook> g_hook{nullptr};
}

void setTranslateHook(TranslateHook hook) {
    g_hook.store(hook);
}

std::string translate(const char* context, const char* source) {
    if (const TranslateHook hook = g_hook.load())
        return hook(context, source);
    return source;
}

std::string substitute(std::string_view pattern, std::initializer_list<std::string_view> args) {
    const std::vector<std::string_view> a(args);
    std::string out;
    out.reserve(pattern.size() + 16);
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        const char c = pattern[i];
        if (c == '%' && i + 1 < pattern.size() && pattern[i + 1] >= '1' && pattern[i + 1] <= '9') {
            const auto idx = static_cast<std::size_t>(pattern[i + 1] - '1');
            if (idx < a.size()) {
                out += a[idx];
                ++i;
                continue;
            }
        }
        out += c;
    }
    return out;
}

} // namespace lpg
