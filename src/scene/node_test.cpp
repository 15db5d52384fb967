// SPDX-License-Identifier: MIT
// Tests of NodeTree: worldFromLocal = worldFromParent * parentFromLocal on hand-worked chains,
// traversal order and matrices, time-parameterised animation, re-parenting and its cycle check.
#include "scene/node.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <random>
#include <sstream>

#include "math/transform.h"

namespace sgl {
namespace {

::testing::AssertionResult matNear(const mat4& a, const mat4& b, float tol = 1e-5f) {
    float d = 0.0f;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
    if (d <= tol) return ::testing::AssertionSuccess();
    std::ostringstream s;
    s << "max diff " << d << "\n  actual   " << a << "\n  expected " << b;
    return ::testing::AssertionFailure() << s.str();
}

vec3 applyPoint(const mat4& m, const vec3& p) { return vec3(m * vec4(p, 1.0f)); }

const vec3 ZAxis(0.0f, 0.0f, 1.0f);

TEST(NodeTree, EmptyAndSingleRoot) {
    NodeTree t;
    EXPECT_EQ(t.size(), 0u);
    EXPECT_TRUE(t.roots().empty());
    const NodeId r = t.addRoot("root");
    EXPECT_EQ(r, 0u);
    EXPECT_EQ(t.size(), 1u);
    EXPECT_EQ(t.name(r), "root");
    EXPECT_EQ(t.parent(r), NoNode);
    EXPECT_TRUE(t.children(r).empty());
    EXPECT_EQ(t.parentFromLocal(r), mat4());
    EXPECT_EQ(t.worldFromLocal(r), mat4());
    EXPECT_FALSE(t.contains(1));
}

TEST(NodeTree, WorldIsParentWorldTimesLocal) {
    // root T(1,0,0), child Rz(90), grandchild T(0,2,0): the grandchild's origin is at
    // T(1,0,0) Rz(90) (0,2,0) = (1,0,0) + (-2,0,0) = (-1,0,0), and its x axis is world +y.
    NodeTree t;
    const NodeId root = t.addRoot("root", translate(vec3(1.0f, 0.0f, 0.0f)));
    const NodeId child = t.addChild(root, "child", rotateDegrees(90.0f, ZAxis));
    const NodeId grand = t.addChild(child, "grand", translate(vec3(0.0f, 2.0f, 0.0f)));
    EXPECT_EQ(t.parent(grand), child);
    EXPECT_EQ(t.children(root), std::vector<NodeId>{child});
    const mat4 w = t.worldFromLocal(grand);
    const float expectedRows[16] = {0, -1, 0, -1,  //
                                    1, 0,  0, 0,   //
                                    0, 0,  1, 0,   //
                                    0, 0,  0, 1};
    EXPECT_TRUE(matNear(w, mat4::fromRows(expectedRows)));
    EXPECT_TRUE(
        matNear(t.worldFromLocal(child), t.worldFromLocal(root) * t.parentFromLocal(child)));
    EXPECT_TRUE(matNear(w, t.worldFromLocal(child) * t.parentFromLocal(grand)));
}

TEST(NodeTree, TraversalIsPreOrderWithMatchingMatrices) {
    NodeTree t;
    const NodeId a = t.addRoot("a", translate(vec3(1.0f, 0.0f, 0.0f)));
    const NodeId a0 = t.addChild(a, "a0", scale(vec3(2.0f)));
    const NodeId b = t.addRoot("b", rotateDegrees(90.0f, ZAxis));
    const NodeId a1 = t.addChild(a, "a1", translate(vec3(0.0f, 3.0f, 0.0f)));
    const NodeId a00 = t.addChild(a0, "a00", translate(vec3(0.0f, 0.0f, 1.0f)));
    const NodeId b0 = t.addChild(b, "b0", translate(vec3(1.0f, 0.0f, 0.0f)));
    std::vector<NodeId> order;
    std::vector<mat4> mats;
    t.traverse(0.0, [&](NodeId id, const mat4& worldFromLocal) {
        order.push_back(id);
        mats.push_back(worldFromLocal);
    });
    EXPECT_EQ(order, (std::vector<NodeId>{a, a0, a00, a1, b, b0}));
    for (std::size_t i = 0; i < order.size(); ++i)
        EXPECT_TRUE(matNear(mats[i], t.worldFromLocal(order[i]))) << t.name(order[i]);
    // Hand-checked points: a00's origin is T(1,0,0) S(2) (0,0,1) = (1,0,2); b0's is Rz(90) (1,0,0).
    EXPECT_TRUE(
        matNear(translate(applyPoint(mats[2], vec3(0.0f))), translate(vec3(1.0f, 0.0f, 2.0f))));
    EXPECT_TRUE(
        matNear(translate(applyPoint(mats[5], vec3(0.0f))), translate(vec3(0.0f, 1.0f, 0.0f))));
    const std::vector<mat4> all = t.worldFromLocalAll();
    ASSERT_EQ(all.size(), t.size());
    for (NodeId id = 0; id < t.size(); ++id) EXPECT_TRUE(matNear(all[id], t.worldFromLocal(id)));
    EXPECT_EQ(t.roots(), (std::vector<NodeId>{a, b}));
}

TEST(NodeTree, TimeIsAParameter) {
    // An orbiting node: parentFromLocal(t) = Rz(90 t degrees) T(2,0,0); a static child at
    // T(0,0,1) follows it. At t = 1 the child's origin is at (0,2,1); at t = 2 at (-2,0,1).
    NodeTree t;
    const NodeId root = t.addRoot("root");
    const NodeId orbit = t.addChild(root, "orbit");
    t.setAnimation(orbit, [](double s) {
        return rotateDegrees(float(90.0 * s), ZAxis) * translate(vec3(2.0f, 0.0f, 0.0f));
    });
    const NodeId moon = t.addChild(orbit, "moon", translate(vec3(0.0f, 0.0f, 1.0f)));
    EXPECT_TRUE(t.isAnimated(orbit));
    EXPECT_FALSE(t.isAnimated(moon));
    auto origin = [&](double s) { return applyPoint(t.worldFromLocal(moon, s), vec3(0.0f)); };
    EXPECT_TRUE(matNear(translate(origin(0.0)), translate(vec3(2.0f, 0.0f, 1.0f))));
    EXPECT_TRUE(matNear(translate(origin(1.0)), translate(vec3(0.0f, 2.0f, 1.0f))));
    EXPECT_TRUE(matNear(translate(origin(2.0)), translate(vec3(-2.0f, 0.0f, 1.0f))));
    // The same through traversal and the batch call, at t = 1.
    const std::vector<mat4> all = t.worldFromLocalAll(1.0);
    EXPECT_TRUE(matNear(all[moon], t.worldFromLocal(moon, 1.0)));
    // Same time, same answer: nothing depends on a clock.
    EXPECT_EQ(t.worldFromLocal(moon, 0.37), t.worldFromLocal(moon, 0.37));
    // Removing the animation restores the static transform.
    t.setAnimation(orbit, {});
    EXPECT_FALSE(t.isAnimated(orbit));
    EXPECT_EQ(t.parentFromLocalAt(orbit, 5.0), mat4());
}

TEST(NodeTree, SetParentMovesTheSubtree) {
    NodeTree t;
    const NodeId a = t.addRoot("a", translate(vec3(10.0f, 0.0f, 0.0f)));
    const NodeId b = t.addRoot("b", translate(vec3(0.0f, 20.0f, 0.0f)));
    const NodeId c = t.addChild(a, "c", translate(vec3(1.0f, 0.0f, 0.0f)));
    const NodeId d = t.addChild(c, "d", translate(vec3(0.0f, 0.0f, 1.0f)));
    t.setParent(c, b);
    EXPECT_TRUE(t.children(a).empty());
    EXPECT_EQ(t.children(b), std::vector<NodeId>{c});
    EXPECT_EQ(t.parent(c), b);
    EXPECT_TRUE(matNear(t.worldFromLocal(d), translate(vec3(1.0f, 20.0f, 1.0f))));
    // Detach to a root; the traversal then visits it after the older roots.
    t.setParent(c, NoNode);
    EXPECT_EQ(t.parent(c), NoNode);
    EXPECT_TRUE(matNear(t.worldFromLocal(d), translate(vec3(1.0f, 0.0f, 1.0f))));
    std::vector<NodeId> order;
    t.traverse(0.0, [&](NodeId id, const mat4&) { order.push_back(id); });
    EXPECT_EQ(order, (std::vector<NodeId>{a, b, c, d}));
    EXPECT_TRUE(t.isAncestorOrSelf(c, d));
    EXPECT_TRUE(t.isAncestorOrSelf(d, d));
    EXPECT_FALSE(t.isAncestorOrSelf(a, d));
}

TEST(NodeTreeDeathTest, CyclesAndBadIdsAreRejected) {
    NodeTree t;
    const NodeId a = t.addRoot("a");
    const NodeId b = t.addChild(a, "b");
    EXPECT_DEATH(t.setParent(a, b), "Check failed");
    EXPECT_DEATH(t.setParent(a, a), "Check failed");
    EXPECT_DEATH(t.addChild(7, "x"), "Check failed");
    EXPECT_DEATH(t.worldFromLocal(9), "Check failed");
}

TEST(NodeTree, RandomChainMatchesGlm) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-2.0f, 2.0f);
    NodeTree t;
    NodeId id = t.addRoot("n0");
    glm::mat4 expected(1.0f);
    for (int i = 0; i < 12; ++i) {
        const vec3 offset(u(rng), u(rng), u(rng));
        const vec3 axis(u(rng), u(rng), u(rng) + 3.0f);
        const float angle = u(rng) * 45.0f;
        const mat4 local = translate(offset) * rotateDegrees(angle, axis);
        if (i == 0) {
            t.setParentFromLocal(id, local);
        } else {
            id = t.addChild(id, "n", local);
        }
        expected = glm::rotate(glm::translate(expected, glm::vec3(offset.x, offset.y, offset.z)),
                               glm::radians(angle), glm::vec3(axis.x, axis.y, axis.z));
    }
    mat4 e;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) e[c][r] = expected[c][r];
    EXPECT_TRUE(matNear(t.worldFromLocal(id), e, 1e-4f));
}

TEST(NodeTree, DeepChainTraversesWithoutRecursion) {
    NodeTree t;
    NodeId id = t.addRoot("n", translate(vec3(0.0f, 0.0f, 0.0f)));
    const int depth = 100000;
    for (int i = 1; i < depth; ++i) id = t.addChild(id, "n", translate(vec3(1.0f, 0.0f, 0.0f)));
    std::size_t visited = 0;
    mat4 last;
    t.traverse(0.0, [&](NodeId, const mat4& m) {
        ++visited;
        last = m;
    });
    EXPECT_EQ(visited, std::size_t(depth));
    EXPECT_EQ(last[3].x, float(depth - 1));  // integer sums are exact in float up to 2^24
}

}  // namespace
}  // namespace sgl
