# GENERATED FILE - DO NOT EDIT.
# Emitted by tools/regenerate.py from the SymPy derivations
#   derivations/closures.py, derivations/equation_of_state.py, derivations/cooling_rates.py, derivations/temperature_ratio.py, derivations/first_sonine.py, derivations/thermal_diffusion_factor.py, derivations/second_sonine.py, derivations/collision_integrals.py
# through the template tools/templates/dimension_module.py.j2.
# sources-sha256: 09c2465223f959fd4d854574a18aec140b9ece442a9abf17a6c754cf37d2c479
# Regenerate with:  python -m tools.regenerate
"""Numeric kernels for d = 3 (hard spheres: Carnahan-Starling (7.2), BMCSL (7.3), (7.4)).

Every function is a numba ``@njit(cache=True)`` scalar kernel except ``evaluate``,
which loops over flat parameter arrays and runs the whole chain
closures -> gamma (n4.1) -> d gamma/d phi (n7) -> transport (order 1, 2) -> Lambda (4).
The package reaches this module only through granseg.chain.
"""
import math

import numpy as np
from numba import njit

D = 3
#: Sonine orders emitted for this dimension.
ORDERS = (1, 2,)
#: Whether the closure provides the intruder chemical potential (needed by D* for phi > 0).
HAS_MU0 = True
#: Columns of the array filled by ``evaluate``.
FIELDS = ("gamma", "dgamma_dphi", "chi", "chi0", "p_star", "beta", "zeta_star", "zeta0_star", "nu_D_star", "D0_star", "D_star", "DT_star", "Lambda", "iterations", )



@njit(cache=True)
def closures(phi, omega):
    """(chi, dchi/dphi, chi0, dchi0/dphi, phi d(mu0/T)/dphi): hard spheres: Carnahan-Starling (7.2), BMCSL (7.3), (7.4). (7.2)-(7.4)"""
    t0 = 1 - (1.0/2.0)*phi
    t1 = phi - 1
    t2 = -t1
    t3 = t2**(-3)
    t4 = t2**(-4)
    t5 = omega + 1
    t6 = 1/t5
    t7 = t2**(-2)
    t8 = 3*omega
    t9 = t6*t7*t8
    t10 = phi**2
    t11 = omega**2
    t12 = t10*t11
    t13 = t5**(-2)
    t14 = t13*t3
    t15 = 4*phi
    t16 = omega**3
    t17 = 3*t11
    t18 = 3*t10
    t19 = phi**3
    chi = t0*t3
    dchi = 3*t0*t4 - (1.0/2.0)*t3
    chi0 = phi*t9 + 2*t12*t14 + 1/t2
    dchi0 = 6*omega*phi*t3*t6 + t11*t14*t15 + 6*t12*t13*t4 + t7 + t9
    dmu0 = -phi*(6*omega*phi - phi*t17 + 3*phi + 9*t10*t11 - t10*t8 - t15*t16 - t16*t18 + 2*t16*t19 - t16 - t17*t19 - t17 - t18 + t19 - t8 - 1)/t1**4
    return (chi, dchi, chi0, dchi0, dmu0)


@njit(cache=True)
def gamma_min(M, alpha0):
    """Lower end of the bracket of gamma: the zero of the bracket of (n6)."""
    g = M*(alpha0 + 1)/(2*M - alpha0 + 1)
    return g


@njit(cache=True)
def residual(gamma, M, omega, alpha, alpha0, chi, chi0):
    """F = gamma zeta0* - M zeta*. (n4.1)"""
    t0 = math.sqrt(math.pi)
    t1 = alpha0 + 1
    t2 = 1/(M + 1)
    t3 = M + gamma
    F = -(2.0/3.0)*math.sqrt(2)*M*chi*t0*(1 - alpha**2) + ((8.0/3.0))*chi0*gamma*t0*t1*t2*math.sqrt(t3)*(1 - (1.0/2.0)*t1*t2*t3/gamma)*(((1.0/2.0))*omega + (1.0/2.0))**2/math.sqrt(M)
    return F


@njit(cache=True)
def residual_dgamma(gamma, M, omega, alpha, alpha0, chi, chi0):
    """dF/dgamma, for Newton. (n4.1)"""
    t0 = math.sqrt(math.pi)
    t1 = (1.0/math.sqrt(M))
    t2 = (((1.0/2.0))*omega + (1.0/2.0))**2
    t3 = M + gamma
    t4 = 1/(M + 1)
    t5 = alpha0 + 1
    t6 = t4*t5
    t7 = ((1.0/2.0))*t6/gamma
    t8 = chi0*t0*t1*t2*t6*(-t3*t7 + 1)
    t9 = math.sqrt(t3)
    t10 = ((8.0/3.0))*t9
    dF = chi0*gamma*t0*t1*t10*t2*t6*(-t7 + ((1.0/2.0))*t3*t4*t5/gamma**2) + ((4.0/3.0))*gamma*t8/t9 + t10*t8
    return dF


@njit(cache=True)
def dgamma_dphi(M, omega, alpha, alpha0, gamma, chi, dchi, chi0, dchi0):
    """d gamma/d phi by implicit differentiation of (n4.1). (n7)"""
    t0 = math.sqrt(math.pi)
    t1 = M + gamma
    t2 = 1/(M + 1)
    t3 = alpha0 + 1
    t4 = t2*t3
    t5 = ((1.0/2.0))*t4/gamma
    t6 = -t1*t5 + 1
    t7 = (1.0/math.sqrt(M))
    t8 = (((1.0/2.0))*omega + (1.0/2.0))**2
    t9 = math.sqrt(t1)
    t10 = ((8.0/3.0))*t9
    t11 = gamma*t0*t10*t4*t7*t8
    t12 = chi0*t0*t4*t6*t7*t8
    dgamma_dphi_ = (((2.0/3.0))*math.sqrt(2)*M*dchi*t0*(1 - alpha**2) - dchi0*t11*t6)/(chi0*t11*(-t5 + ((1.0/2.0))*t1*t2*t3/gamma**2) + ((4.0/3.0))*gamma*t12/t9 + t10*t12)
    return dgamma_dphi_


@njit(cache=True)
def state(M, omega, phi, alpha, alpha0, gamma, chi, dchi, chi0):
    """(p*, beta, zeta*, zeta0*, nu_D*). (n1), (2.2), (n5), (n6), (n4)"""
    t0 = chi*phi
    t1 = 4*t0
    t2 = 2*dchi*phi**2
    t3 = math.sqrt(math.pi)
    t4 = M + gamma
    t5 = (alpha0 + 1)/(M + 1)
    t6 = chi0*t3*math.sqrt(t4)*t5*(((1.0/2.0))*omega + (1.0/2.0))**2/math.sqrt(M)
    p_star = 2*t0*(alpha + 1) + 1
    beta = alpha*t1 + alpha*t2 + t1 + t2 + 1
    zeta_star = ((2.0/3.0))*math.sqrt(2)*chi*t3*(1 - alpha**2)
    zeta0_star = ((8.0/3.0))*t6*(1 - (1.0/2.0)*t4*t5/gamma)
    nu_D_star = ((4.0/3.0))*t6
    return (p_star, beta, zeta_star, zeta0_star, nu_D_star)


@njit(cache=True)
def thermal_diffusion_factor(p_star, beta, D0_star, D_star, DT_star, gstar):
    """Lambda. (4)"""
    Lambda = (DT_star*beta - (D0_star + D_star)*(gstar + p_star))/(D0_star*beta)
    return Lambda


@njit(cache=True)
def strong_gravity_limit(beta, D0_star, D_star):
    """lim Lambda/|g*| for g* -> -inf. (4), (7)"""
    Lambda = (D0_star + D_star)/(D0_star*beta)
    return Lambda


@njit(cache=True)
def transport_sonine1(M, omega, phi, alpha, alpha0, gamma, dgamma, chi, dchi, chi0, dchi0, dmu0):
    """(D0*, D^T*, D*) in Sonine order 1. (n2), (n3), (5)"""
    t0 = alpha0 + 1
    t1 = M + gamma
    t2 = M + 1
    t3 = ((3.0/4.0))*math.sqrt(M)*t2/(math.sqrt(math.pi)*chi0*t0*math.sqrt(t1)*(((1.0/2.0))*omega + (1.0/2.0))**2)
    t4 = chi*phi
    t5 = 4*t4
    t6 = 2*dchi*phi**2
    D0_star = gamma*t3
    DT_star = t3*(((1.0/2.0))*M*chi0*phi*t0*(omega + 1)**3/t2 - M*(2*t4*(alpha + 1) + 1) + gamma)
    D_star = t3*(-M*(alpha*t5 + alpha*t6 + t5 + t6 + 1) + dgamma*phi + dmu0*t0*t1/(2*M + 2))
    return (D0_star, DT_star, D_star)


@njit(cache=True)
def transport_sonine2(M, omega, phi, alpha, alpha0, gamma, dgamma, chi, dchi, chi0, dchi0, dmu0):
    """(D0*, D^T*, D*) in Sonine order 2. (a1)-(a12)"""
    t0 = omega + 1
    t1 = 1/gamma
    t2 = M*t1
    t3 = t2 + 1
    t4 = M + 1
    t5 = t4**(-2)
    t6 = 12*t5
    t7 = 1/t4
    t8 = 42*t7
    t9 = M**2
    t10 = gamma**(-2)
    t11 = t10*t9
    t12 = alpha0*t5
    t13 = 24*t12
    t14 = alpha0**2
    t15 = t14*t6
    t16 = t2*t5
    t17 = 24*t16
    t18 = t2*t7
    t19 = t12*t2
    t20 = alpha0*t7
    t21 = t2*t20
    t22 = t11*t7
    t23 = t11*t20
    t24 = -alpha0*t8 + t11*t13 + t11*t15 + t11*t6 + 30*t11 + t13 + t14*t17 + t15 + t17 - 75*t18 + 48*t19 + 82*t2 - 75*t21 - 33*t22 - 33*t23 + t6 - t8 + 49
    t25 = alpha0 + 1
    t26 = t25**2*t5
    t27 = 1/M
    t28 = gamma*t27
    t29 = math.sqrt(math.pi)
    t30 = math.sqrt(2)
    t31 = t30*(1 - alpha**2)
    t32 = (1.0/math.sqrt(M))
    t33 = math.sqrt(gamma)
    t34 = t0**2
    t35 = (1.0/math.sqrt(t3))
    t36 = 4*t5
    t37 = 14*t7
    t38 = 8*t12
    t39 = t14*t36
    t40 = 8*t16
    t41 = chi0*t25*t7
    t42 = t34*t41
    t43 = t35*t42
    t44 = t29*t32
    t45 = t43*t44
    t46 = 1/(((1.0/90.0))*math.pi*chi0**2*t0**4*t24*t26*t28/t3 - (1.0/6.0)*t33*t45*(-(2.0/3.0)*chi*t2*t29*t31 + ((1.0/15.0))*chi0*t25*t29*t32*t33*t34*t35*t7*(-alpha0*t37 + t11*t36 + t11*t38 + t11*t39 + t14*t40 - 19*t18 + 16*t19 + 10*t2 - 19*t21 - 5*t22 - 5*t23 + t36 - t37 + t38 + t39 + t40 + 13)))
    t47 = math.sqrt(t3)**-3
    t48 = t42*t47
    t49 = gamma**(-3)
    t50 = t5*t9
    t51 = 9*alpha0
    t52 = M*t5
    t53 = 3*alpha0
    t54 = t5*(6*t14 + t53 + 2) + 5*t50 + t52*(1 - t51)
    t55 = ((1.0/10.0))*t7
    t56 = phi*t0**3
    t57 = alpha + 1
    t58 = 2*alpha
    t59 = chi*phi
    t60 = math.sqrt(M)**3/(chi*t57*((49.0/16.0) - (33.0/16.0)*alpha))
    t61 = t30*t60*(((3.0/5.0))*t57**2*t59*(t58 - 1) + 1)
    t62 = math.sqrt(gamma)**5
    t63 = 4*t7
    t64 = alpha0*t63
    t65 = t48*(t18 + t20 + t21 + t7 - 1)*(t2*t63 + t2*t64 + t63 + t64 + 1)/t62
    t66 = ((1.0/6.0))*t45*t62
    t67 = 2*chi
    t68 = t43/t33
    t69 = alpha*phi*t31*t60*(dchi*phi + t67)
    t70 = 4*t59
    t71 = dchi*phi**2
    D0_star = ((1.0/30.0))*math.sqrt(gamma)**3*t24*t44*t46*t48
    DT_star = t46*(((1.0/30.0))*chi0*t24*t25*t29*t32*t33*t34*t47*t7*(((1.0/2.0))*M*t41*t56 - M*(phi*t57*t67 + 1) + gamma + ((5.0/32.0))*t61*t68) - t66*(chi0*t25*t49*t55*t56*t9*(6*t26 + t28*(t54 - 5)) + t1 + ((3.0/32.0))*t61*t65))
    D_star = t46*(((1.0/30.0))*chi0*t24*t25*t29*t32*t33*t34*t47*t7*(-M*(alpha*t70 + t58*t71 + t70 + 2*t71 + 1) + dgamma*phi + dmu0*t25*(M + gamma)/(2*M + 2) - (3.0/32.0)*t68*t69) - t66*(dgamma*phi*t10 + dmu0*t25*t27*t55*(3*M**3*t26*t49 + t11*t54 - 5*t2*t3 + t2*(t5*(3*t14 - t53 + 5) + 11*t50 + t52*(13 - t51))) - (9.0/160.0)*t65*t69))
    return (D0_star, DT_star, D_star)


@njit(cache=True)
def solve_gamma(M, omega, alpha, alpha0, chi, chi0):
    """Root of F(gamma) = gamma zeta0* - M zeta* (n4.1); returns (gamma, iterations).

    F is increasing and convex above gamma_min (see derivations/temperature_ratio.py),
    so after bracketing the root from the right, Newton's iterates decrease
    monotonically onto it: no starting-guess luck, quadratic convergence.
    """
    lo = gamma_min(M, alpha0)
    if residual(lo, M, omega, alpha, alpha0, chi, chi0) >= 0.0:
        return lo, 0  # zeta* = 0 (alpha = 1): the root is gamma_min itself
    hi = max(2.0 * lo, lo + 1.0)
    iterations = 0
    while residual(hi, M, omega, alpha, alpha0, chi, chi0) < 0.0:
        hi *= 2.0
        iterations += 1
    g = hi
    for _ in range(200):
        iterations += 1
        f = residual(g, M, omega, alpha, alpha0, chi, chi0)
        if f <= 0.0:
            break
        step = f / residual_dgamma(g, M, omega, alpha, alpha0, chi, chi0)
        g_new = g - step
        if g_new < lo:  # only by round-off, when the root sits at gamma_min
            g_new = 0.5 * (g + lo)
        if g - g_new <= 1e-14 * g:
            # Quadratic convergence: after a step this small the error is ~(1e-14)^2,
            # below the residual's round-off, which would only stall further steps.
            g = g_new
            break
        g = g_new
    return g, iterations


@njit(cache=True)
def evaluate(M, omega, phi, alpha, alpha0, gstar, order, use_dgamma, equipartition, out):
    """Fill out[i, :] with FIELDS for each parameter point i (flat float64 arrays).

    order: Sonine order; use_dgamma=False drops d gamma/d phi (the criterion of
    the paper's Ref. [G08]); equipartition=True imposes T0 = T (gamma = 1).
    gstar = -inf selects the |g*| -> infinity limit: the Lambda column then holds
    lim Lambda/|g*| = (D0* + D*)/(beta D0*).
    """
    for i in range(M.shape[0]):
        chi, dchi, chi0, dchi0, dmu0 = closures(phi[i], omega[i])
        if equipartition:
            gamma, iterations = 1.0, 0
            dgamma_dphi_ = 0.0
        else:
            gamma, iterations = solve_gamma(M[i], omega[i], alpha[i], alpha0[i], chi, chi0)
            dgamma_dphi_ = dgamma_dphi(M[i], omega[i], alpha[i], alpha0[i], gamma, chi, dchi, chi0, dchi0)
        dgamma = dgamma_dphi_ if use_dgamma else 0.0
        p_star, beta, zeta_star, zeta0_star, nu_D_star = state(M[i], omega[i], phi[i], alpha[i], alpha0[i], gamma, chi, dchi, chi0)
        if order == 1:
            D0_star, DT_star, D_star = transport_sonine1(M[i], omega[i], phi[i], alpha[i], alpha0[i], gamma, dgamma, chi, dchi, chi0, dchi0, dmu0)
        elif order == 2:
            D0_star, DT_star, D_star = transport_sonine2(M[i], omega[i], phi[i], alpha[i], alpha0[i], gamma, dgamma, chi, dchi, chi0, dchi0, dmu0)
        else:
            D0_star, DT_star, D_star = math.nan, math.nan, math.nan
        if math.isinf(gstar[i]):
            Lambda = strong_gravity_limit(beta, D0_star, D_star)
        else:
            Lambda = thermal_diffusion_factor(p_star, beta, D0_star, D_star, DT_star, gstar[i])
        out[i, 0] = gamma
        out[i, 1] = dgamma_dphi_
        out[i, 2] = chi
        out[i, 3] = chi0
        out[i, 4] = p_star
        out[i, 5] = beta
        out[i, 6] = zeta_star
        out[i, 7] = zeta0_star
        out[i, 8] = nu_D_star
        out[i, 9] = D0_star
        out[i, 10] = D_star
        out[i, 11] = DT_star
        out[i, 12] = Lambda
        out[i, 13] = iterations
