// SPDX-License-Identifier: MIT
// The lecture section of the catalog: legacygl.js's demos and the lecture's topics, in the
// order the course introduces them. The entries live in app/lecture_*.cpp.
#include "app/lecture_demos.h"

namespace sgl {

std::vector<CatalogEntry> lectureEntries() {
    using namespace lecture;
    std::vector<CatalogEntry> e;
    e.push_back(hello2dEntry());
    e.push_back(hello3dEntry());
    e.push_back(displistEntry());
    e.push_back(zBufferEntry());
    e.push_back(zFightingEntry());
    e.push_back(depthRangeEntry());
    e.push_back(depthRangeLectureEntry());
    e.push_back(painterEntry());
    e.push_back(pick2dEntry());
    e.push_back(pick3dEntry());
    e.push_back(meshViewerEntry());
    e.push_back(quaternionEntry());
    e.push_back(quaternionInterpolationEntry());
    return e;
}

}  // namespace sgl
