// SPDX-License-Identifier: MIT
#include "raster/fragment_ops.h"

#include <algorithm>

#include "raster/tile_rasterizer.h"

namespace sgl {

FragmentContext FragmentContext::make(const PipelineState& s, const Program& p, Framebuffer& fb) {
    FragmentContext c;
    c.state = &s;
    c.program = &p;
    c.layout = p.layout();
    c.framebuffer = &fb;
    c.depthTest = s.depthTest && fb.depthFormat() != DepthFormat::None;
    c.depthWrite = c.depthTest && s.depthWrite;
    c.writesDepth = p.writesDepth();
    c.readsFragCoord = p.readsFragCoord();
    c.shadesLanes = p.shadesLanes() && !p.mayDiscard() && !c.writesDepth;
    c.direct = p.directColor(c.directColor) && c.directColor.count >= 0 &&
               c.directColor.count <= 4 && c.directColor.first >= 0 &&
               c.directColor.first + c.directColor.count <= c.layout.count;
    c.directPacked = floatToRgba8(c.directColor.constant);
    c.allSmooth = true;
    for (int v = 0; v < c.layout.count && v < MaxVaryings; ++v) {
        c.smoothVaryings |= c.layout.interpolation[size_t(v)] == Interpolation::Smooth;
        c.linearVaryings |= c.layout.interpolation[size_t(v)] == Interpolation::NoPerspective;
        c.allSmooth = c.allSmooth && c.layout.interpolation[size_t(v)] == Interpolation::Smooth;
    }
    c.blend = s.blend.enabled;
    c.colorWriteAll = s.colorWrite[0] && s.colorWrite[1] && s.colorWrite[2] && s.colorWrite[3];
    c.colorWriteAny = s.colorWrite[0] || s.colorWrite[1] || s.colorWrite[2] || s.colorWrite[3];
    c.directFast = c.direct && !c.blend && c.colorWriteAll && !c.writesDepth;
    c.wireFast = c.directFast && c.directColor.count == 0 && c.depthWrite &&
                 fb.depthFormat() == DepthFormat::D24S8 &&
                 (s.depthFunc == CompareFunc::Less || s.depthFunc == CompareFunc::LessEqual);
    c.triangleKernel = selectTriangleKernel(c);
    c.smallTriangleBlocks = smallTriangleBlocksEnabled();
    return c;
}

namespace {

float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

// Source or destination factor (GL 4.6 table 17.2) for one channel k (3 = alpha).
float factor(BlendFactor f, const vec4& s, const vec4& d, const vec4& c, int k) {
    switch (f) {
        case BlendFactor::Zero: return 0.0f;
        case BlendFactor::One: return 1.0f;
        case BlendFactor::SrcColor: return s[k];
        case BlendFactor::OneMinusSrcColor: return 1.0f - s[k];
        case BlendFactor::DstColor: return d[k];
        case BlendFactor::OneMinusDstColor: return 1.0f - d[k];
        case BlendFactor::SrcAlpha: return s.w;
        case BlendFactor::OneMinusSrcAlpha: return 1.0f - s.w;
        case BlendFactor::DstAlpha: return d.w;
        case BlendFactor::OneMinusDstAlpha: return 1.0f - d.w;
        case BlendFactor::ConstantColor: return c[k];
        case BlendFactor::OneMinusConstantColor: return 1.0f - c[k];
        case BlendFactor::ConstantAlpha: return c.w;
        case BlendFactor::OneMinusConstantAlpha: return 1.0f - c.w;
        case BlendFactor::SrcAlphaSaturate: return k == 3 ? 1.0f : std::min(s.w, 1.0f - d.w);
    }
    return 0.0f;
}

float equation(BlendEquation e, float s, float sf, float d, float df) {
    switch (e) {
        case BlendEquation::Add: return s * sf + d * df;
        case BlendEquation::Subtract: return s * sf - d * df;
        case BlendEquation::ReverseSubtract: return d * df - s * sf;
        case BlendEquation::Min: return std::min(s, d);  // factors ignored (§17.3.6.1)
        case BlendEquation::Max: return std::max(s, d);
    }
    return s;
}

}  // namespace

void blendPixel(const BlendState& b, const vec4& srcIn, uint8_t* dst, const bool (&mask)[4]) {
    const vec4 s = clamp(srcIn, 0.0f, 1.0f);
    const vec4 d(dst[0] / 255.0f, dst[1] / 255.0f, dst[2] / 255.0f, dst[3] / 255.0f);
    const vec4 c = clamp(b.constant, 0.0f, 1.0f);
    for (int k = 0; k < 4; ++k) {
        if (!mask[k]) continue;
        const bool alpha = k == 3;
        const float sf = factor(alpha ? b.srcAlpha : b.srcRgb, s, d, c, k);
        const float df = factor(alpha ? b.dstAlpha : b.dstRgb, s, d, c, k);
        const float r = equation(alpha ? b.eqAlpha : b.eqRgb, s[k], sf, d[k], df);
        dst[k] = floatToUnorm8(clamp01(r));
    }
}

int processQuad(const FragmentContext& ctx, FragmentQuad& quad, const double (&depth)[4],
                const uint32_t* pretestedKeys) {
    Framebuffer& fb = *ctx.framebuffer;
    const PipelineState& st = *ctx.state;
    const DepthFormat fmt = fb.depthFormat();
    const int w = fb.width();
    uint32_t* depthRow = fmt != DepthFormat::None ? fb.depthKeys() : nullptr;

    uint32_t keys[4] = {0, 0, 0, 0};
    uint32_t mask = quad.mask;
    for (int i = 0; i < 4; ++i) quad.gl_FragDepth[i] = quad.gl_FragCoord[i].z;

    auto lanePos = [&](int i) { return size_t(quad.y + (i >> 1)) * size_t(w) + size_t(quad.x + (i & 1)); };
    auto depthTest = [&](uint32_t m) {
        uint32_t pass = 0;
        for (int i = 0; i < 4; ++i) {
            if (!(m & (1u << i))) continue;
            if (compare(st.depthFunc, keys[i], depthRow[lanePos(i)])) pass |= 1u << i;
        }
        return pass;
    };

    // Early depth test: the program cannot change depth, so testing before shading gives the
    // same result. The depth write waits until after shading, since a discard cancels it.
    if (ctx.depthTest && !ctx.writesDepth) {
        if (pretestedKeys) {  // earlyDepthTest already reduced quad.mask
            for (int i = 0; i < 4; ++i) keys[i] = pretestedKeys[i];
        } else {
            for (int i = 0; i < 4; ++i) keys[i] = depthToKey(fmt, depth[i]);
            mask = depthTest(mask);
        }
        if (!mask) return 0;
    }

    quad.mask = mask;
    ctx.program->fragment(quad);
    mask &= quad.mask;  // a shader may only remove coverage
    if (!mask) return 0;

    if (ctx.depthTest && ctx.writesDepth) {
        for (int i = 0; i < 4; ++i) keys[i] = depthToKey(fmt, double(quad.gl_FragDepth[i]));
        mask = depthTest(mask);
        if (!mask) return 0;
    }
    if (ctx.depthWrite)
        for (int i = 0; i < 4; ++i)
            if (mask & (1u << i)) depthRow[lanePos(i)] = keys[i];

    int written = 0;
    for (int i = 0; i < 4; ++i) {
        if (!(mask & (1u << i))) continue;
        ++written;
        if (!ctx.colorWriteAny) continue;
        uint8_t* dst = fb.color(quad.x + (i & 1), quad.y + (i >> 1));
        const vec4& c = quad.gl_FragColor[i];
        if (ctx.blend) {
            blendPixel(st.blend, c, dst, st.colorWrite);
        } else {
            const uint8_t v[4] = {floatToUnorm8(c.x), floatToUnorm8(c.y), floatToUnorm8(c.z),
                                  floatToUnorm8(c.w)};
            for (int k = 0; k < 4; ++k)
                if (st.colorWrite[k]) dst[k] = v[k];
        }
    }
    return written;
}

}  // namespace sgl
