#include "summaryfields.h"

#include <algorithm>

namespace lpg {

std::string SummaryUnit::fileKey(std::string_view key) const {
    std::string out(key);
    if (symbol.empty())
        return out;
    out += '_';
    out += symbol;
    std::replace(out.begin() + static_cast<std::ptrdiff_t>(key.size()), out.end(), '/', '_');
    return out;
}

} // namespace lpg
