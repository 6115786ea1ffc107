// The built-in glyph types' shapes (DESIGN 3, seed appendix C) as formulas of a point (a, b, c) of the
// glyph's cube, in one place: glyphs/glyph_formulas.h compiles this text as C++ (real = double) for the
// voxelizers and the CPU renderer's near level; the OpenGL renderer compiles the same text as GLSL
// (real = float, glyph_formulas.h's kGlslGlyphFormulas) for its near level. Each region is a field:
// <= 0 inside, > 0 outside, its gradient the outward normal where the boundary is. Only what both
// languages share: real/int scalars, abs, min, max, sqrt, literals with a decimal point; // comments,
// no preprocessor lines inside the macro call.
VOL_SHADER_SOURCE(

// Cross (seed C.1-C.5): a cube of half-width 1/3 growing parabolic bulges f(t) = 1/3 + v (2/3 - 6 t^2).
// The 2D mask in a plane (p, q): the square, or the bulge along p, or along q.
VOL_SHADER_FN real crossMaskField(real p, real q, real v) {
    p = abs(p);
    q = abs(q);
    real third = 1.0 / 3.0;
    real fp = third + v * (2.0 / 3.0 - 6.0 * p * p), fq = third + v * (2.0 / 3.0 - 6.0 * q * q);
    return min(max(p - third, q - third), min(max(p - third, q - fp), max(q - third, p - fq)));
}
// The cube: |a|, |b|, |c| <= 1/3.
VOL_SHADER_FN real crossCubeField(real a, real b, real c) { return max(abs(a), max(abs(b), abs(c))) - 1.0 / 3.0; }
// The solid: the AND of the three plane images (seed C.4).
VOL_SHADER_FN real crossWholeField(real a, real b, real c, real v) {
    return max(crossMaskField(a, b, v), max(crossMaskField(a, c, v), crossMaskField(b, c, v)));
}
// Materials: 1 cube, 2 bulge.
VOL_SHADER_FN int crossMaterial(real a, real b, real c, real v) {
    if (crossWholeField(a, b, c, v) > 0.0) return 0;
    return crossCubeField(a, b, c) <= 0.0 ? 1 : 2;
}
VOL_SHADER_FN real crossRegionField(int m, real a, real b, real c, real v) {
    if (m == 1) return crossCubeField(a, b, c);
    return max(crossWholeField(a, b, c, v), -crossCubeField(a, b, c));  // the bulges: the solid outside the cube
}

// Diamond (seed C.6-C.8): rho <= 1 and v rho <= 1 - |b|, in squares (rho2 = a^2 + c^2); material 1.
VOL_SHADER_FN real diamondField(real rho2, real b, real v) {
    real top = 1.0 - abs(b);
    return max(rho2 - 1.0, v * v * rho2 - top * top);
}

// Hourglass (seed C.9-C.13): R = 15/16, wall 1/16, the waist moving in by 13/16 at v = 1.
VOL_SHADER_CONST real kHourglassR = 15.0 / 16.0;
VOL_SHADER_CONST real kHourglassWall = 1.0 / 16.0;
VOL_SHADER_CONST real kHourglassDepth = 13.0 / 16.0;
VOL_SHADER_FN real hourglassGlassRadius(real b, real v) { return kHourglassR - kHourglassDepth * v * (1.0 - (b / kHourglassR) * (b / kHourglassR)); }
VOL_SHADER_FN real hourglassSandTop(real s) { return -45.0 / 64.0 + (90.0 / 64.0) * s; }
// Its parts, each <= 0 inside its bound.
struct HourglassParts {
    real cap;    // head or foot: 7/8 <= |b| <= 1 within the rounded rim r(b) = R + sqrt(wall^2 - (|b| - R)^2)
    real span;   // |b| <= R
    real outer;  // within the glass's outer radius
    real inner;  // within its inner radius (1 where the wall closes the inside)
    real sand;   // below the sand's top
};
VOL_SHADER_FN HourglassParts hourglassParts(real rho2, real b, real v, real s) {
    HourglassParts p;
    real ab = abs(b);
    real e = ab - kHourglassR;
    real rim = kHourglassWall * kHourglassWall - e * e;  // < 0: beyond the rim's rounding
    p.cap = max(0.875 - ab, ab - 1.0);
    if (rim < 0.0) p.cap = max(p.cap, 1.0);
    else {
        real r = kHourglassR + sqrt(rim);
        p.cap = max(p.cap, rho2 - r * r);
    }
    p.span = ab - kHourglassR;
    real outer = hourglassGlassRadius(b, v);
    p.outer = rho2 - outer * outer;
    real inner = outer - kHourglassWall;
    p.inner = inner <= 0.0 ? 1.0 : rho2 - inner * inner;
    p.sand = b - hourglassSandTop(s);
    return p;
}
// Materials: 1 glass, 2 sand, 3 head, 4 foot.
VOL_SHADER_FN int hourglassMaterial(real rho2, real b, real v, real s) {
    HourglassParts p = hourglassParts(rho2, b, v, s);
    if (p.cap <= 0.0) return b > 0.0 ? 3 : 4;
    if (p.span > 0.0 || p.outer > 0.0) return 0;
    if (p.inner > 0.0) return 1;
    return p.sand <= 0.0 ? 2 : 0;
}
VOL_SHADER_FN real hourglassRegionField(int m, real rho2, real b, real v, real s) {
    HourglassParts p = hourglassParts(rho2, b, v, s);
    if (m == 3) return max(p.cap, -b);
    if (m == 4) return max(p.cap, b);
    if (m == 1) return max(max(-p.cap, p.span), max(p.outer, -p.inner));
    if (m == 2) return max(max(-p.cap, p.span), max(max(p.outer, p.inner), p.sand));
    return 1.0;
}

// The light of a sample of a region from its field at the sample (f0) and a step h along a, b and c
// (fa, fb, fc: forward differences): the cosine between the outward normal and the direction towards
// the viewer (-view), or 2 where the sample lies more than `reach` inside (no normal: uniform
// surroundings, lit fully, as a voxel of normal code 0).
VOL_SHADER_FN real fieldLambert(real f0, real fa, real fb, real fc, real h, real reach, real vx, real vy, real vz) {
    real gx = fa - f0, gy = fb - f0, gz = fc - f0;
    real g = sqrt(gx * gx + gy * gy + gz * gz);
    if (!(g > 0.0) || -f0 * h > reach * g) return 2.0;
    return -(gx * vx + gy * vy + gz * vz) / g;
}
VOL_SHADER_CONST real kFieldStep = 1.0 / 4096.0;  // h, glyph units (exact in float and double)

// By formula number (GlyphType::formula(): 1 cross, 2 diamond, 3 hourglass), for the renderers.
VOL_SHADER_FN int formulaMaterial(int formula, real a, real b, real c, real shape, real sand) {
    if (formula == 1) return crossMaterial(a, b, c, shape);
    if (formula == 2) return diamondField(a * a + c * c, b, shape) <= 0.0 ? 1 : 0;
    if (formula == 3) return hourglassMaterial(a * a + c * c, b, shape, sand);
    return 0;
}
VOL_SHADER_FN real formulaRegionField(int formula, int m, real a, real b, real c, real shape, real sand) {
    if (formula == 1) return crossRegionField(m, a, b, c, shape);
    if (formula == 2) return diamondField(a * a + c * c, b, shape);
    if (formula == 3) return hourglassRegionField(m, a * a + c * c, b, shape, sand);
    return 1.0;
}

)
