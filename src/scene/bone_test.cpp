// SPDX-License-Identifier: MIT
// Tests of the A3 Task 4 skeleton: pose and model matrices against matrices worked out by hand
// from the A3 definitions (pose = parentPose * T(position) * T(j) R(axis, angle) T(-j),
// model = pose * S(scale)), a glm cross-check, and the Slider's integer/clamping rules.
#include "scene/bone.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <random>
#include <sstream>

#include "math/transform.h"

namespace sgl {
namespace {

// A 4x4 written row by row, as on paper.
mat4 rows(float a00, float a01, float a02, float a03, float a10, float a11, float a12, float a13,
          float a20, float a21, float a22, float a23) {
    const float v[16] = {a00, a01, a02, a03, a10,  a11,  a12,  a13,
                         a20, a21, a22, a23, 0.0f, 0.0f, 0.0f, 1.0f};
    return mat4::fromRows(v);
}

::testing::AssertionResult matNear(const mat4& a, const mat4& b, float tol = 1e-5f) {
    float d = 0.0f;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
    if (d <= tol) return ::testing::AssertionSuccess();
    std::ostringstream s;
    s << "max diff " << d << "\n  actual   " << a << "\n  expected " << b;
    return ::testing::AssertionFailure() << s.str();
}

constexpr int Hip = int(Task4Bone::Hip), Thigh = int(Task4Bone::LeftThigh),
              Shin = int(Task4Bone::LeftShin), Foot = int(Task4Bone::LeftFoot);

TEST(Bone, Task4SkeletonHasA3Constants) {
    const Skeleton s = makeTask4Skeleton();
    ASSERT_EQ(s.size(), 4);
    EXPECT_EQ(s.bone(Hip).parent, Bone::NoParent);
    EXPECT_EQ(s.bone(Thigh).parent, Hip);
    EXPECT_EQ(s.bone(Shin).parent, Thigh);
    EXPECT_EQ(s.bone(Foot).parent, Shin);
    EXPECT_EQ(s.bone(Thigh).position, vec3(0.5f, -1.1f, 0.1f));
    EXPECT_EQ(s.bone(Foot).scale, vec3(0.15f, 0.1f, 0.3f));
    EXPECT_EQ(s.bone(Foot).jointLocation, vec3(0.0f, 0.1f, -0.25f));
    EXPECT_EQ(s.bone(Hip).jointAxis, vec3(0.0f, 1.0f, 0.0f));
    EXPECT_EQ(s.bone(Shin).jointAxis, vec3(1.0f, 0.0f, 0.0f));
    for (int i = 0; i < 4; ++i) EXPECT_EQ(s.bone(i).jointAngleDegrees, 0.0f);
}

TEST(Bone, RestPosesArePureTranslationsAlongTheChain) {
    // At rest each pose is T(sum of positions up the chain).
    const Skeleton s = makeTask4Skeleton();
    EXPECT_TRUE(matNear(s.computePoseMatrix(Hip), rows(1, 0, 0, 0, 0, 1, 0, 1.5f, 0, 0, 1, 0)));
    EXPECT_TRUE(
        matNear(s.computePoseMatrix(Thigh), rows(1, 0, 0, 0.5f, 0, 1, 0, 0.4f, 0, 0, 1, 0.1f)));
    EXPECT_TRUE(
        matNear(s.computePoseMatrix(Shin), rows(1, 0, 0, 0.5f, 0, 1, 0, -1.1f, 0, 0, 1, 0.1f)));
    EXPECT_TRUE(
        matNear(s.computePoseMatrix(Foot), rows(1, 0, 0, 0.5f, 0, 1, 0, -2.0f, 0, 0, 1, 0.3f)));
    // model = pose * S(half-extents): the diagonal carries the scale, translation unchanged.
    EXPECT_TRUE(matNear(s.computeModelMatrix(Foot),
                        rows(0.15f, 0, 0, 0.5f, 0, 0.1f, 0, -2.0f, 0, 0, 0.3f, 0.3f)));
}

TEST(Bone, Knee90) {
    // Shin local = T(0,-1.5,0) T(0,0.7,0) Rx(90) T(0,-0.7,0). Rx(90) maps (x,y,z) to (x,-z,y),
    // so p -> (x, -0.8 - z, y - 0.7): columns x->(1,0,0), y->(0,0,1), z->(0,-1,0), t (0,-0.8,-0.7).
    // Thigh pose is T(0.5, 0.4, 0.1), so the shin pose's translation is (0.5, -0.4, -0.6).
    Skeleton s = makeTask4Skeleton();
    s.setJointAngle(Shin, 90.0f);
    EXPECT_TRUE(
        matNear(s.computePoseMatrix(Shin), rows(1, 0, 0, 0.5f, 0, 0, -1, -0.4f, 0, 1, 0, -0.6f)));
    EXPECT_TRUE(matNear(s.computeModelMatrix(Shin),
                        rows(0.1f, 0, 0, 0.5f, 0, 0, -0.1f, -0.4f, 0, 0.7f, 0, -0.6f)));
    // Foot (angle 0) = shinPose * T(0,-0.9,0.2): t = (0.5,-0.4,-0.6) + (0, -0.2, -0.9).
    EXPECT_TRUE(
        matNear(s.computePoseMatrix(Foot), rows(1, 0, 0, 0.5f, 0, 0, -1, -0.6f, 0, 1, 0, -1.5f)));
    EXPECT_TRUE(matNear(s.computeModelMatrix(Foot),
                        rows(0.15f, 0, 0, 0.5f, 0, 0, -0.3f, -0.6f, 0, 0.1f, 0, -1.5f)));
    // The parents do not move.
    EXPECT_TRUE(
        matNear(s.computePoseMatrix(Thigh), rows(1, 0, 0, 0.5f, 0, 1, 0, 0.4f, 0, 0, 1, 0.1f)));
}

TEST(Bone, HipRotation90AboutY) {
    // Ry(90) maps (x,y,z) to (z, y, -x). Hip pose = T(0,1.5,0) Ry(90) (joint at the origin).
    Skeleton s = makeTask4Skeleton();
    s.setJointAngle(Hip, 90.0f);
    EXPECT_TRUE(matNear(s.computePoseMatrix(Hip), rows(0, 0, 1, 0, 0, 1, 0, 1.5f, -1, 0, 0, 0)));
    EXPECT_TRUE(
        matNear(s.computeModelMatrix(Hip), rows(0, 0, 0.2f, 0, 0, 0.3f, 0, 1.5f, -0.5f, 0, 0, 0)));
    // Thigh = hipPose * T(0.5,-1.1,0.1): t = (0,1.5,0) + (0.1, -1.1, -0.5).
    EXPECT_TRUE(
        matNear(s.computePoseMatrix(Thigh), rows(0, 0, 1, 0.1f, 0, 1, 0, 0.4f, -1, 0, 0, -0.5f)));
}

TEST(Bone, HipAngleMinus90ThenKnee90StraightensTheShin) {
    // Thigh at -90: Rx(-90) maps (x,y,z) to (x, z, -y); with the joint at (0,0.7,0) and
    // position (0.5,-1.1,0.1), thigh local p -> (x + 0.5, z - 0.4, 0.8 - y), and the hip's
    // T(0,1.5,0) gives thigh pose p -> (x + 0.5, z + 1.1, 0.8 - y).
    Skeleton s = makeTask4Skeleton();
    s.setJointAngle(Thigh, -90.0f);
    EXPECT_TRUE(
        matNear(s.computePoseMatrix(Thigh), rows(1, 0, 0, 0.5f, 0, 0, 1, 1.1f, 0, -1, 0, 0.8f)));
    // Knee +90 (shin local p -> (x, -0.8 - z, y - 0.7)) undoes the rotation:
    // thigh(shin(p)) = (x + 0.5, y + 0.4, z + 1.6), a pure translation.
    s.setJointAngle(Shin, 90.0f);
    EXPECT_TRUE(
        matNear(s.computePoseMatrix(Shin), rows(1, 0, 0, 0.5f, 0, 1, 0, 0.4f, 0, 0, 1, 1.6f)));
}

TEST(Bone, Ankle30AboutOffsetJoint) {
    // Foot local = T(p) T(j) Rx(30) T(-j) with p = (0,-0.9,0.2), j = (0,0.1,-0.25):
    // linear part Rx(30) = [1 0 0; 0 c -s; 0 s c], translation p + j - Rx(30) j with
    // Rx(30) j = (0, 0.1c + 0.25s, 0.1s - 0.25c). The shin's rest pose adds (0.5,-1.1,0.1).
    Skeleton s = makeTask4Skeleton();
    s.setJointAngle(Foot, 30.0f);
    const float c = std::sqrt(3.0f) / 2.0f, sn = 0.5f;
    const float ty = -0.9f + 0.1f - (0.1f * c + 0.25f * sn);
    const float tz = 0.2f - 0.25f - (0.1f * sn - 0.25f * c);
    EXPECT_TRUE(matNear(s.computePoseMatrix(Foot),
                        rows(1, 0, 0, 0.5f, 0, c, -sn, ty - 1.1f, 0, sn, c, tz + 0.1f)));
    EXPECT_TRUE(
        matNear(s.computeModelMatrix(Foot), rows(0.15f, 0, 0, 0.5f, 0, 0.1f * c, -0.3f * sn,
                                                 ty - 1.1f, 0, 0.1f * sn, 0.3f * c, tz + 0.1f)));
}

TEST(Bone, JointPointStaysFixedUnderItsOwnRotation) {
    // The joint (position + jointLocation in the parent's space) does not move whatever the
    // bone's angle.
    Skeleton s = makeTask4Skeleton();
    for (int i = 0; i < 4; ++i) {
        const Bone& b = s.bone(i);
        const vec4 jointLocal(b.jointLocation, 1.0f);
        const vec4 before = s.computePoseMatrix(i) * jointLocal;
        s.setJointAngle(i, 37.0f);
        const vec4 after = s.computePoseMatrix(i) * jointLocal;
        EXPECT_NEAR(before.x, after.x, 1e-5f) << i;
        EXPECT_NEAR(before.y, after.y, 1e-5f) << i;
        EXPECT_NEAR(before.z, after.z, 1e-5f) << i;
        s.setJointAngle(i, 0.0f);
    }
}

TEST(Bone, MatchesGlmForRandomAngles) {
    // glm as an independent oracle of the same definition, in double precision.
    std::mt19937 rng(480);
    std::uniform_real_distribution<float> angle(-160.0f, 160.0f);
    for (int trial = 0; trial < 50; ++trial) {
        Skeleton s = makeTask4Skeleton();
        for (int i = 0; i < 4; ++i) s.setJointAngle(i, angle(rng));
        glm::dmat4 parentPose(1.0);
        const std::vector<mat4> poses = s.computePoseMatrices();
        const std::vector<mat4> models = s.computeModelMatrices();
        for (int i = 0; i < 4; ++i) {
            const Bone& b = s.bone(i);
            const glm::dvec3 p(b.position.x, b.position.y, b.position.z);
            const glm::dvec3 j(b.jointLocation.x, b.jointLocation.y, b.jointLocation.z);
            const glm::dvec3 a(b.jointAxis.x, b.jointAxis.y, b.jointAxis.z);
            glm::dmat4 local = glm::translate(glm::dmat4(1.0), p);
            local = glm::translate(local, j);
            local = glm::rotate(local, glm::radians(double(b.jointAngleDegrees)), a);
            local = glm::translate(local, -j);
            const glm::dmat4 pose = parentPose * local;
            const glm::dmat4 model = glm::scale(pose, glm::dvec3(b.scale.x, b.scale.y, b.scale.z));
            mat4 poseF, modelF;
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) {
                    poseF[c][r] = float(pose[c][r]);
                    modelF[c][r] = float(model[c][r]);
                }
            EXPECT_TRUE(matNear(s.computePoseMatrix(i), poseF, 2e-6f)) << trial << " " << i;
            EXPECT_TRUE(matNear(poses[std::size_t(i)], poseF, 2e-6f));
            EXPECT_TRUE(matNear(s.computeModelMatrix(i), modelF, 2e-6f));
            EXPECT_TRUE(matNear(models[std::size_t(i)], modelF, 2e-6f));
            parentPose = pose;
        }
    }
}

TEST(BoneDeathTest, AddBoneRejectsForwardParents) {
    Skeleton s;
    Bone b;
    b.parent = 0;  // no bone 0 yet
    EXPECT_DEATH(s.addBone(b), "Check failed");
}

TEST(Slider, Task4DefinitionsMatchA3) {
    ASSERT_EQ(Task4Sliders.size(), 4u);
    const int expected[4][4] = {{-90, 90, 0, 0}, {-160, 20, 0, 1}, {0, 160, 0, 2}, {-30, 90, 0, 3}};
    const char* labels[4] = {"Hip rotation", "Hip angle", "Knee angle", "Ankle angle"};
    for (int i = 0; i < 4; ++i) {
        const SliderDef& d = Task4Sliders[std::size_t(i)];
        EXPECT_EQ(d.label, labels[i]);
        EXPECT_EQ(d.min, expected[i][0]);
        EXPECT_EQ(d.max, expected[i][1]);
        EXPECT_EQ(d.initial, expected[i][2]);
        EXPECT_EQ(d.boneIndex, expected[i][3]);
    }
}

TEST(Slider, InitialValueFiresCallbackOnce) {
    // A3 computes floor(min + ((initial - min) / (max - min)) * (max - min)); for every Task 4
    // slider that is exactly 0 (e.g. -160 + (160/180) * 180 must not round down to -1).
    for (const SliderDef& d : Task4Sliders) {
        int calls = 0, last = 12345;
        const Slider s(d.min, d.max, d.initial, [&](int v) {
            ++calls;
            last = v;
        });
        EXPECT_EQ(s.value(), 0) << d.label;
        EXPECT_EQ(calls, 1);
        EXPECT_EQ(last, 0);
    }
}

TEST(Slider, SetValueClampsAndFiresOnlyOnChange) {
    int calls = 0, last = 0;
    Slider s(-160, 20, 0, [&](int v) {
        ++calls;
        last = v;
    });
    calls = 0;
    EXPECT_TRUE(s.setValue(25));
    EXPECT_EQ(s.value(), 20);
    EXPECT_EQ(last, 20);
    EXPECT_FALSE(s.setValue(20));  // unchanged: no callback
    EXPECT_FALSE(s.setValue(99));  // clamps to 20 again: no callback
    EXPECT_EQ(calls, 1);
    EXPECT_TRUE(s.setValue(-1000));
    EXPECT_EQ(s.value(), -160);
    EXPECT_EQ(calls, 2);
}

TEST(Slider, SetPositionFloorsToIntegers) {
    Slider ankle(-30, 90, 0);
    // 0.21 of 120 is 25.2: floor(-30 + 25.2) = floor(-4.8) = -5 (floor, not truncation).
    ankle.setPosition(0.21);
    EXPECT_EQ(ankle.value(), -5);
    ankle.setPosition(0.5);
    EXPECT_EQ(ankle.value(), 30);
    ankle.setPosition(1.7);  // past the right end
    EXPECT_EQ(ankle.value(), 90);
    ankle.setPosition(-0.3);
    EXPECT_EQ(ankle.value(), -30);
    Slider knee(0, 160, 0);
    knee.setPosition(0.9999);  // 159.98 -> 159
    EXPECT_EQ(knee.value(), 159);
    EXPECT_EQ(knee.percentage(), 99);  // floor(100 * 159 / 160)
    knee.setValue(80);
    EXPECT_EQ(knee.percentage(), 50);
}

TEST(Slider, Task4RigDrivesTheJoints) {
    Task4Rig rig;
    for (int i = 0; i < 4; ++i) EXPECT_EQ(rig.skeleton().bone(i).jointAngleDegrees, 0.0f);
    EXPECT_EQ(rig.setSliderValue(2, 90), 90);
    EXPECT_EQ(rig.skeleton().bone(Shin).jointAngleDegrees, 90.0f);
    EXPECT_EQ(rig.sliderLabel(2), "Knee angle: 90 deg");
    // Out of range values clamp, and the joint gets the clamped value.
    EXPECT_EQ(rig.setSliderValue(2, 500), 160);
    EXPECT_EQ(rig.skeleton().bone(Shin).jointAngleDegrees, 160.0f);
    EXPECT_EQ(rig.setSliderValue(0, -91), -90);
    EXPECT_EQ(rig.skeleton().bone(Hip).jointAngleDegrees, -90.0f);
    EXPECT_EQ(rig.sliderLabel(0), "Hip rotation: -90 deg");
    EXPECT_EQ(rig.setSliderPosition(3, 0.21), -5);
    EXPECT_EQ(rig.skeleton().bone(Foot).jointAngleDegrees, -5.0f);
    EXPECT_EQ(rig.sliderLabel(1), "Hip angle: 0 deg");
    // The slider-driven pose equals the hand-computed knee-90 pose.
    rig.setSliderValue(0, 0);
    rig.setSliderValue(2, 90);
    rig.setSliderValue(3, 0);
    EXPECT_TRUE(matNear(rig.skeleton().computePoseMatrix(Shin),
                        rows(1, 0, 0, 0.5f, 0, 0, -1, -0.4f, 0, 1, 0, -0.6f)));
}

}  // namespace
}  // namespace sgl
