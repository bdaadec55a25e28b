/*
 * soil_drucker_prager.h -- elastic-perfectly plastic Drucker-Prager soil, stress update of
 * one particle (Bui, Fukagawa, Sako & Ohno 2008, Int. J. Numer. Anal. Meth. Geomech.
 * 32:1537, "BFSO 2008" below; Sect. 3 and its return algorithm).
 *
 * State: the Cauchy stress of plane strain, sigma = {s_xx, s_yy, s_zz, s_xy} [Pa], with
 * s_zz kept (it is not zero in plane strain), tension positive.  Rates from the velocity
 * gradient: strain rate  eps^{ab} = (v^a_{,b} + v^b_{,a}) / 2, given as {e_xx, e_yy, e_xy}
 * with e_zz = 0 (plane strain), and spin  w^{ab} = (v^a_{,b} - v^b_{,a}) / 2, given as its one
 * component w_xy = (dvx/dy - dvy/dx) / 2 [s-1].
 *
 * Constants (computed once in soil_dp_init):
 *   K = E / (3 (1 - 2 nu)),  G = E / (2 (1 + nu))
 *   alpha_phi = tan(phi) / sqrt(9 + 12 tan^2 phi),  k_c = 3 c / sqrt(9 + 12 tan^2 phi)
 *   alpha_psi = tan(psi) / sqrt(9 + 12 tan^2 psi)        (plane-strain fit to Mohr-Coulomb)
 *
 * Yield function, I_1 = s_xx + s_yy + s_zz, s = sigma - I_1/3 I, J_2 = s:s / 2
 * (with s_xy counted twice):
 *   f = \sqrt{J_2} + \alpha_\phi I_1 - k_c                                  (BFSO 2008)
 *
 * Stress rate, Jaumann form, e = eps - tr(eps)/3 I the deviatoric strain rate (3D deviator:
 * e_zz = -tr(eps)/3):
 *   \dot\sigma^{ab} = \sigma^{ag}\dot\omega^{bg} + \sigma^{gb}\dot\omega^{ag}
 *                   + 2G\dot e^{ab} + K\dot\varepsilon^{gg}\delta^{ab}
 *                   - \dot\lambda [3K\alpha_\psi\delta^{ab} + (G/\sqrt{J_2}) s^{ab}]
 *   \dot\lambda = [3\alpha_\phi K\dot\varepsilon^{gg} + (G/\sqrt{J_2}) s^{ab}\dot\varepsilon^{ab}]
 *               / (9\alpha_\phi\alpha_\psi K + G)
 * In 2D the Jaumann terms are  ds_xx += 2 s_xy w_xy, ds_yy -= 2 s_xy w_xy,
 * ds_xy += w_xy (s_yy - s_xx), ds_zz += 0.  The numerator has the stress deviator s (one
 * printing has s-dot there): with s it is the consistency condition df/dt = 0 on the surface.
 *
 * Plastic flow applies only when the stress is on (or beyond) the surface and loading:
 *   f >= -tol  and  \sqrt{J_2} > tol  and  \dot\lambda > 0,
 *   tol = SOIL_DP_TOL * max(k_c, |I_1|, 1 Pa),  SOIL_DP_TOL = 1e-9.
 * The relative 1e-9 sits far above the round-off left by the return below (~1e-15) and far
 * below any physical elastic margin.  At the apex (sqrt(J_2) <= tol) the flow direction
 * s / sqrt(J_2) is undefined: the step is elastic and the return corrections act instead.
 *
 * Return corrections after sigma += dt dsigma/dt, in this order (BFSO 2008):
 *   (1) tension cracking, when -alpha_phi I_1 + k_c < 0 (beyond the apex):
 *       s_aa -= (I_1 - k_c/alpha_phi)/3 for aa = xx, yy, zz; s_xy unchanged.
 *       Not applied for phi = 0 (alpha_phi = 0): that surface is a cylinder with no apex,
 *       so this model then has no tension cut-off.
 *   (2) scaling back, when -alpha_phi I_1 + k_c < sqrt(J_2), i.e. f > 0:
 *       r = (-alpha_phi I_1 + k_c) / sqrt(J_2),  s_aa = r s^{aa} + I_1/3,  s_xy = r s^{xy}
 *       (I_1 kept; one printing has sqrt(J_2)/3 in place of I_1/3, a typo).  r is clamped at
 *       0 against round-off just past the apex, so a cracked state lands on the apex.
 *
 * Maximum shear strain of an accumulated strain {e_xx, e_yy, e_xy} (for output):
 *   gamma_max = \sqrt{(e_xx - e_yy)^2 + \gamma_xy^2},  gamma_xy = 2 e_xy.
 *
 * Parameters: E [Pa] > 0, nu [1] in (0, 0.5), phi [rad] in [0, pi/2), c [Pa] >= 0,
 * psi [rad] in [0, phi] (0: no dilatancy).  Angles are in degrees at the public API of
 * scoursph.h and in radians here.
 */
#ifndef SCOURSPH_SOIL_DRUCKER_PRAGER_H
#define SCOURSPH_SOIL_DRUCKER_PRAGER_H

#include <math.h>

#define SOIL_DP_TOL 1e-9          /* relative tolerance of the on-surface test [1] */

/* Flags returned by soil_dp_return (a bit mask; same values as enum sph_soil_dp_applied). */
enum soil_dp_applied { SOIL_DP_CRACKED = 1, SOIL_DP_SCALED = 2 };

struct soil_dp {
    double E, nu;         /* Young's modulus [Pa], Poisson's ratio [1] */
    double phi, c, psi;   /* friction angle [rad], cohesion [Pa], dilatancy angle [rad] */
    double K, G;          /* bulk and shear moduli [Pa] */
    double alpha_phi;     /* D-P friction coefficient [1] */
    double k_c;           /* D-P cohesion coefficient [Pa] */
    double alpha_psi;     /* D-P dilatancy coefficient [1] */
};

/* I_1 [Pa], deviator s[4] [Pa] and sqrt(J_2) [Pa] of sigma = {s_xx, s_yy, s_zz, s_xy}. */
static inline void soil_dp_invariants(const double sigma[4], double s[4], double *i1, double *sqrt_j2)
{
    double m;
    *i1 = sigma[0] + sigma[1] + sigma[2];
    m = *i1 / 3.0;
    s[0] = sigma[0] - m;
    s[1] = sigma[1] - m;
    s[2] = sigma[2] - m;
    s[3] = sigma[3];
    *sqrt_j2 = sqrt(0.5 * (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]) + s[3] * s[3]);
}

/* f from the invariants [Pa] (the one expression both the yield test and the return use). */
static inline double soil_dp_f(const struct soil_dp *m, double i1, double sqrt_j2)
{
    return sqrt_j2 + m->alpha_phi * i1 - m->k_c;
}

/* gamma_max [1] of an accumulated strain {e_xx, e_yy, e_xy}. */
static inline double soil_dp_max_shear_strain(const double strain[3])
{
    double d = strain[0] - strain[1], g = 2.0 * strain[2];
    return sqrt(d * d + g * g);
}

/* NULL if the parameters are valid, else a message naming the first bad one. */
const char *soil_dp_invalid(double E, double nu, double phi, double c, double psi);

/* Store the parameters and derive K, G, alpha_phi, k_c, alpha_psi. Returns 0 or -1. */
int soil_dp_init(struct soil_dp *m, double E, double nu, double phi, double c, double psi);

/* Yield function f [Pa] of sigma: < 0 inside, 0 on the surface. */
double soil_dp_yield(const struct soil_dp *m, const double sigma[4]);

/* lambda_dot [s-1] at deviator s, invariants (i1, q = sqrt(J2)), strain rate d, tr = tr(d);
 * 0 off the surface, at the apex or when unloading (tolerance above).  Branch-free (the
 * division of an off-surface state is computed and not taken), so a pass over all particles
 * vectorises (soil_sph.c). */
static inline double soil_dp_lambda_dot(const struct soil_dp *m, const double s[4], double i1, double q,
                                        const double d[3], double tr)
{
    const double a1 = fabs(i1), kc = m->k_c > a1 ? m->k_c : a1;
    const double scale = kc > 1.0 ? kc : 1.0; /* max(k_c, |I1|, 1 Pa); selects, so it vectorises */
    const double tol = SOIL_DP_TOL * scale;
    const int on = (soil_dp_f(m, i1, q) >= -tol) & (q > tol);
    const double s_d = s[0] * d[0] + s[1] * d[1] + 2.0 * s[3] * d[2];   /* s:eps, e_zz = 0 */
    const double lam = (3.0 * m->alpha_phi * m->K * tr + m->G * s_d / q)
                       / (9.0 * m->alpha_phi * m->alpha_psi * m->K + m->G);
    return (on & (lam > 0.0)) ? lam : 0.0;
}

/* Stress rate dsigma/dt [Pa s-1] into rate[4]; returns lambda_dot [s-1] (0 when elastic). */
static inline double soil_dp_rate(const struct soil_dp *m, const double sigma[4], const double strain_rate[3],
                                  double spin, double rate[4])
{
    const double *d = strain_rate;
    double s[4], i1, q;
    const double tr = d[0] + d[1];
    const double e[4] = { d[0] - tr / 3.0, d[1] - tr / 3.0, -tr / 3.0, d[2] };   /* deviator, e_zz = 0 */
    const double kt = m->K * tr, g2 = 2.0 * m->G;
    soil_dp_invariants(sigma, s, &i1, &q);
    /* Jaumann terms sigma^{ag} w^{bg} + sigma^{gb} w^{ag}, then Hooke's law */
    rate[0] = 2.0 * sigma[3] * spin + g2 * e[0] + kt;
    rate[1] = -2.0 * sigma[3] * spin + g2 * e[1] + kt;
    rate[2] = g2 * e[2] + kt;
    rate[3] = spin * (sigma[1] - sigma[0]) + g2 * e[3];
    const double lam = soil_dp_lambda_dot(m, s, i1, q, d, tr);
    const int plastic = lam > 0.0;
    const double vol = lam * 3.0 * m->K * m->alpha_psi, dev = lam * m->G / q;
    rate[0] = plastic ? rate[0] - (vol + dev * s[0]) : rate[0];
    rate[1] = plastic ? rate[1] - (vol + dev * s[1]) : rate[1];
    rate[2] = plastic ? rate[2] - (vol + dev * s[2]) : rate[2];
    rate[3] = plastic ? rate[3] - dev * s[3] : rate[3];
    return lam;
}

/* The two return corrections, each alone; they return 1 when they changed sigma, else 0.
 * Inline and without branches (the unchanged case subtracts 0 or selects the old value, both
 * exact), so the leapfrog's kick of all soil stresses vectorises (soil_sph_kick_stress). */
static inline int soil_dp_tension_crack(const struct soil_dp *m, double sigma[4])
{
    const double i1 = sigma[0] + sigma[1] + sigma[2];
    /* phi = 0: no apex, no cut-off */
    const int crack = (m->alpha_phi > 0.0) & (-m->alpha_phi * i1 + m->k_c < 0.0);
    const double shift = crack ? (i1 - m->k_c / m->alpha_phi) / 3.0 : 0.0;
    sigma[0] -= shift;
    sigma[1] -= shift;
    sigma[2] -= shift;
    return crack;
}

static inline int soil_dp_scale_back(const struct soil_dp *m, double sigma[4])
{
    double s[4], i1, q, r, mean;
    soil_dp_invariants(sigma, s, &i1, &q);
    const int scale = soil_dp_f(m, i1, q) > 0.0;        /* else inside or on the surface */
    r = (-m->alpha_phi * i1 + m->k_c) / q;              /* q > 0 where scale: f > 0 needs it */
    r = r < 0.0 ? 0.0 : r;                              /* round-off just past the apex */
    mean = i1 / 3.0;
    sigma[0] = scale ? r * s[0] + mean : sigma[0];
    sigma[1] = scale ? r * s[1] + mean : sigma[1];
    sigma[2] = scale ? r * s[2] + mean : sigma[2];
    sigma[3] = scale ? r * s[3] : sigma[3];
    return scale;
}

/* Both corrections in order (cracking, then scaling); returns the soil_dp_applied mask. */
static inline int soil_dp_return(const struct soil_dp *m, double sigma[4])
{
    const int cracked = soil_dp_tension_crack(m, sigma);
    return (cracked ? SOIL_DP_CRACKED : 0) | (soil_dp_scale_back(m, sigma) ? SOIL_DP_SCALED : 0);
}

/* One explicit step in place: sigma += dt dsigma/dt, then soil_dp_return.  dt [s]. */
void soil_dp_update(const struct soil_dp *m, double sigma[4], const double strain_rate[3], double spin,
                    double dt);

#endif
