// Dielectric Fresnel reflectance per polarisation, and Bravais' effective indices for a tilted fibre.
#ifndef HS_FRESNEL_GLSL
#define HS_FRESNEL_GLSL
#include "hs_common.glsl"

// Perpendicular (s) reflectance; n = n_transmitted / n_incident. Total internal reflection when the
// refracted sine exceeds 1   DESIGN §3
float hs_fresnel_perp(float n, float sin_i) {
    float sin_t = sin_i / n;
    if (sin_t >= 1.0f || sin_i >= 1.0f) return 1.0f;
    float cos_i = hs_safe_sqrt(1.0f - sin_i * sin_i);
    float cos_t = hs_safe_sqrt(1.0f - sin_t * sin_t);
    float r = (cos_i - n * cos_t) / (cos_i + n * cos_t);
    return r * r;
}

// Parallel (p) reflectance, same conventions.
float hs_fresnel_par(float n, float sin_i) {
    float sin_t = sin_i / n;
    if (sin_t >= 1.0f || sin_i >= 1.0f) return 1.0f;
    float cos_i = hs_safe_sqrt(1.0f - sin_i * sin_i);
    float cos_t = hs_safe_sqrt(1.0f - sin_t * sin_t);
    float r = (n * cos_i - cos_t) / (n * cos_i + cos_t);
    return r * r;
}

// Unpolarised: perpendicular term with eta1 (eta'), parallel term with eta2 (eta'')   DESIGN §3
float hs_fresnel(float eta1, float eta2, float sin_i) {
    return 0.5f * (hs_fresnel_perp(eta1, abs(sin_i)) + hs_fresnel_par(eta2, abs(sin_i)));
}

// Cosine of theta_d, kept away from 0 so that 1/cos^2 and eta' stay finite at grazing angles.
float hs_cos_td(float sin_td) { return max(hs_safe_sqrt(1.0f - sin_td * sin_td), 1e-3f); }

// Bravais' eta' = sqrt(eta^2 - sin^2 theta_d) / cos theta_d   DESIGN §3
float hs_bravais_eta1(float eta, float sin_td) {
    return hs_safe_sqrt(eta * eta - sin_td * sin_td) / hs_cos_td(sin_td);
}

// Bravais' eta'' = eta^2 cos theta_d / sqrt(eta^2 - sin^2 theta_d)   DESIGN §3
float hs_bravais_eta2(float eta, float sin_td) {
    return eta * eta * hs_cos_td(sin_td) / max(hs_safe_sqrt(eta * eta - sin_td * sin_td), 1e-6f);
}

#endif
