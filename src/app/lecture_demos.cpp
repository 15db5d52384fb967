// SPDX-License-Identifier: MIT
// The lecture's demos (being written; see issue #3).
#include "app/catalog.h"

namespace sgl {

std::vector<CatalogEntry> lectureEntries() { return {}; }

}  // namespace sgl
