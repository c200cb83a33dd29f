#pragma once

// Translatable text for the computation core.
//
// The core has no Qt, but every message it produces reaches a user. Messages are written as
// `lpg::translate("Context", "source text with %1 placeholders")` so that lupdate extracts them
// (the project runs lupdate with -tr-function-alias translate+=lpg::translate); the GUI installs
// a hook that forwards to QCoreApplication::translate.

#include <initializer_list>
#include <string>
#include <string_view>

namespace lpg {

using TranslateHook = std::string (*)(const char* context, const char* source);

//! Installs the function that translates core messages (nullptr = English source text).
void setTranslateHook(TranslateHook hook);

//! The translation of `source` in `context`, or `source` itself.
std::string translate(const char* context, const char* source);

//! Replaces %1 … %9 in `pattern` by `args` in order (like QString::arg with several args).
std::string substitute(std::string_view pattern, std::initializer_list<std::string_view> args);

} // namespace lpg
