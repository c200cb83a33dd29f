#pragma once

namespace lpg::ui {

//! Routes the core's lpg::translate() through QCoreApplication::translate, so the model's
//! English message texts can be translated with the application's .qm files.
void installCoreTranslation();

} // namespace lpg::ui
