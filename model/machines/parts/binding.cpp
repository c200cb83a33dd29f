#include "machines/parts/binding.h"

#include <mutex>
#include <set>

namespace lpg::parts {

std::string_view intern(std::string text) {
    static std::mutex mutex;
    static std::set<std::string> texts; // nodes never move: the views stay valid
    const std::lock_guard lock(mutex);
    return *texts.insert(std::move(text)).first;
}

std::string lowerFirst(std::string_view label) {
    std::string s(label);
    if (!s.empty() && s[0] >= 'A' && s[0] <= 'Z' &&
        !(s.size() > 1 && s[1] >= 'A' && s[1] <= 'Z')) // keep "PTO"
        s[0] = static_cast<char>(s[0] - 'A' + 'a');
    return s;
}

} // namespace lpg::parts
