// SPDX-License-Identifier: MIT
// A3 Task 4 bones, skeleton chaining, the leg and the slider value rules (bone.h).
#include "scene/bone.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "math/transform.h"
#include "util/check.h"
#include "util/string_printf.h"

namespace sgl {

mat4 Bone::parentFromBone() const {
    // A3 Task 3's rotateAroundAxisAtPoint(axis, angle, point) = T(p) R T(-p), in degrees;
    // rotateDegrees keeps whole multiples of 90 exact.
    const mat4 aboutJoint = translate(jointLocation) * rotateDegrees(jointAngleDegrees, jointAxis) *
                            translate(-jointLocation);
    return translate(position) * aboutJoint;
}

int Skeleton::addBone(const Bone& bone) {
    CHECK(bone.parent == Bone::NoParent || (bone.parent >= 0 && bone.parent < size()));
    bones_.push_back(bone);
    return size() - 1;
}

const Bone& Skeleton::bone(int index) const {
    CHECK(index >= 0 && index < size());
    return bones_[std::size_t(index)];
}

Bone& Skeleton::bone(int index) {
    CHECK(index >= 0 && index < size());
    return bones_[std::size_t(index)];
}

void Skeleton::setJointAngle(int boneIndex, float angleDegrees) {
    bone(boneIndex).setJointAngle(angleDegrees);
}

mat4 Skeleton::computePoseMatrix(int boneIndex) const {
    const Bone& b = bone(boneIndex);
    const mat4 local = b.parentFromBone();
    return b.parent == Bone::NoParent ? local : computePoseMatrix(b.parent) * local;
}

mat4 Skeleton::computeModelMatrix(int boneIndex) const {
    return computePoseMatrix(boneIndex) * scale(bone(boneIndex).scale);
}

std::vector<mat4> Skeleton::computePoseMatrices() const {
    // Parents precede children (addBone checks it), so one forward pass suffices.
    std::vector<mat4> poses(bones_.size());
    for (std::size_t i = 0; i < bones_.size(); ++i) {
        const Bone& b = bones_[i];
        const mat4 local = b.parentFromBone();
        poses[i] = b.parent == Bone::NoParent ? local : poses[std::size_t(b.parent)] * local;
    }
    return poses;
}

std::vector<mat4> Skeleton::computeModelMatrices() const {
    std::vector<mat4> models = computePoseMatrices();
    for (std::size_t i = 0; i < bones_.size(); ++i) models[i] = models[i] * scale(bones_[i].scale);
    return models;
}

Skeleton makeTask4Skeleton() {
    auto makeBone = [](int parent, vec3 position, vec3 halfExtents, vec3 jointLocation,
                       vec3 jointAxis) {
        Bone b;
        b.parent = parent;
        b.position = position;
        b.scale = halfExtents;
        b.jointLocation = jointLocation;
        b.jointAxis = jointAxis;
        return b;
    };
    const vec3 xAxis(1.0f, 0.0f, 0.0f), yAxis(0.0f, 1.0f, 0.0f);
    Skeleton s;
    const int hip = s.addBone(makeBone(Bone::NoParent, {0.0f, 1.5f, 0.0f}, {0.5f, 0.3f, 0.2f},
                                       {0.0f, 0.0f, 0.0f}, yAxis));
    const int thigh = s.addBone(
        makeBone(hip, {0.5f, -1.1f, 0.1f}, {0.1f, 0.7f, 0.1f}, {0.0f, 0.7f, 0.0f}, xAxis));
    const int shin = s.addBone(
        makeBone(thigh, {0.0f, -1.5f, 0.0f}, {0.1f, 0.7f, 0.1f}, {0.0f, 0.7f, 0.0f}, xAxis));
    const int foot = s.addBone(
        makeBone(shin, {0.0f, -0.9f, 0.2f}, {0.15f, 0.1f, 0.3f}, {0.0f, 0.1f, -0.25f}, xAxis));
    CHECK(hip == int(Task4Bone::Hip) && thigh == int(Task4Bone::LeftThigh) &&
          shin == int(Task4Bone::LeftShin) && foot == int(Task4Bone::LeftFoot));
    return s;
}

Slider::Slider(int min, int max, int initial, Callback callback)
    : min_(min), max_(max), callback_(std::move(callback)) {
    CHECK_LE(min, max);
    // A3 divides by (max - min); a one-value slider has only min to offer.
    setPosition(max == min ? 0.0 : double(initial - min) / double(max - min));
}

bool Slider::setValue(int v) {
    v = std::clamp(v, min_, max_);
    if (hasValue_ && v == value_) return false;
    value_ = v;
    hasValue_ = true;
    if (callback_) callback_(v);
    return true;
}

bool Slider::setPosition(double fraction) {
    CHECK(!std::isnan(fraction));
    // Clamp in double before converting, so far-off fractions cannot overflow int.
    const double v = std::floor(double(min_) + fraction * double(max_ - min_));
    return setValue(int(std::clamp(v, double(min_), double(max_))));
}

int Slider::percentage() const {
    if (max_ == min_) return 0;
    const double p = std::floor(100.0 * double(value_ - min_) / double(max_ - min_));
    return int(std::clamp(p, 0.0, 100.0));
}

std::string sliderLabelText(const SliderDef& def, int value) {
    return stringPrintf("%.*s: %d deg", int(def.label.size()), def.label.data(), value);
}

Task4Rig::Task4Rig() : skeleton_(makeTask4Skeleton()) {
    for (const SliderDef& def : Task4Sliders) sliders_.emplace_back(def.min, def.max, def.initial);
    // A3's sliders fire their callback once at creation, setting each joint to the initial
    // value.
    for (int i = 0; i < int(sliders_.size()); ++i) syncBone(i);
}

const Slider& Task4Rig::slider(int sliderIndex) const {
    CHECK(sliderIndex >= 0 && sliderIndex < int(sliders_.size()));
    return sliders_[std::size_t(sliderIndex)];
}

void Task4Rig::syncBone(int sliderIndex) {
    skeleton_.setJointAngle(Task4Sliders[std::size_t(sliderIndex)].boneIndex,
                            float(slider(sliderIndex).value()));
}

int Task4Rig::setSliderValue(int sliderIndex, int v) {
    slider(sliderIndex);  // bounds check
    sliders_[std::size_t(sliderIndex)].setValue(v);
    syncBone(sliderIndex);
    return sliders_[std::size_t(sliderIndex)].value();
}

int Task4Rig::setSliderPosition(int sliderIndex, double fraction) {
    slider(sliderIndex);  // bounds check
    sliders_[std::size_t(sliderIndex)].setPosition(fraction);
    syncBone(sliderIndex);
    return sliders_[std::size_t(sliderIndex)].value();
}

std::string Task4Rig::sliderLabel(int sliderIndex) const {
    return sliderLabelText(Task4Sliders[std::size_t(sliderIndex)], slider(sliderIndex).value());
}

}  // namespace sgl
