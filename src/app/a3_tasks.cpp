// SPDX-License-Identifier: MIT
// The assignment's tasks 1-7 (being written; see issue #3).
#include "app/catalog.h"

namespace sgl {

std::vector<CatalogEntry> assignmentEntries() { return {}; }

}  // namespace sgl
