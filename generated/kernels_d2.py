# GENERATED FILE - DO NOT EDIT.
# Emitted by tools/regenerate.py from the SymPy derivations
#   derivations/closures.py, derivations/equation_of_state.py, derivations/cooling_rates.py, derivations/temperature_ratio.py, derivations/first_sonine.py, derivations/thermal_diffusion_factor.py, derivations/second_sonine.py, derivations/collision_integrals.py
# through the template tools/templates/dimension_module.py.j2.
# sources-sha256: 09c2465223f959fd4d854574a18aec140b9ece442a9abf17a6c754cf37d2c479
# Regenerate with:  python -m tools.regenerate
"""Numeric kernels for d = 2 (hard disks: Henderson chi, Jenkins-Mancini chi0 (no mu0)).

Every function is a numba ``@njit(cache=True)`` scalar kernel except ``evaluate``,
which loops over flat parameter arrays and runs the whole chain
closures -> gamma (n4.1) -> d gamma/d phi (n7) -> transport (order 1, 2) -> Lambda (4).
The package reaches this module only through granseg.chain.
"""
import math

import numpy as np
from numba import njit

D = 2
#: Sonine orders emitted for this dimension.
ORDERS = (1, 2,)
#: Whether the closure provides the intruder chemical potential (needed by D* for phi > 0).
HAS_MU0 = False
#: Columns of the array filled by ``evaluate``.
FIELDS = ("gamma", "dgamma_dphi", "chi", "chi0", "p_star", "beta", "zeta_star", "zeta0_star", "nu_D_star", "D0_star", "D_star", "DT_star", "Lambda", "iterations", )



@njit(cache=True)
def closures(phi, omega):
    """(chi, dchi/dphi, chi0, dchi0/dphi, phi d(mu0/T)/dphi): hard disks: Henderson chi, Jenkins-Mancini chi0 (no mu0). (7.2)-(7.4)"""
    t0 = 1 - (7.0/16.0)*phi
    t1 = 1 - phi
    t2 = t1**(-2)
    t3 = t1**(-3)
    t4 = omega/(omega + 1)
    t5 = ((9.0/8.0))*t2*t4
    chi = t0*t2
    dchi = 2*t0*t3 - (7.0/16.0)*t2
    chi0 = phi*t5 + 1/t1
    dchi0 = ((9.0/4.0))*phi*t3*t4 + t2 + t5
    dmu0 = 0.0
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
    F = -(1.0/2.0)*math.sqrt(2)*M*chi*t0*(1 - alpha**2) + 2*chi0*gamma*t0*t1*t2*math.sqrt(t3)*(1 - (1.0/2.0)*t1*t2*t3/gamma)*(((1.0/2.0))*omega + (1.0/2.0))/math.sqrt(M)
    return F


@njit(cache=True)
def residual_dgamma(gamma, M, omega, alpha, alpha0, chi, chi0):
    """dF/dgamma, for Newton. (n4.1)"""
    t0 = math.sqrt(math.pi)
    t1 = (1.0/math.sqrt(M))
    t2 = M + gamma
    t3 = 1/(M + 1)
    t4 = alpha0 + 1
    t5 = t3*t4
    t6 = ((1.0/2.0))*t5/gamma
    t7 = ((1.0/2.0))*omega + (1.0/2.0)
    t8 = chi0*t0*t1*t5*t7*(-t2*t6 + 1)
    t9 = math.sqrt(t2)
    t10 = 2*t9
    dF = chi0*gamma*t0*t1*t10*t5*t7*(-t6 + ((1.0/2.0))*t2*t3*t4/gamma**2) + gamma*t8/t9 + t10*t8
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
    t8 = ((1.0/2.0))*omega + (1.0/2.0)
    t9 = math.sqrt(t1)
    t10 = 2*t9
    t11 = gamma*t0*t10*t4*t7*t8
    t12 = chi0*t0*t4*t6*t7*t8
    dgamma_dphi_ = (((1.0/2.0))*math.sqrt(2)*M*dchi*t0*(1 - alpha**2) - dchi0*t11*t6)/(chi0*t11*(-t5 + ((1.0/2.0))*t1*t2*t3/gamma**2) + gamma*t12/t9 + t10*t12)
    return dgamma_dphi_


@njit(cache=True)
def state(M, omega, phi, alpha, alpha0, gamma, chi, dchi, chi0):
    """(p*, beta, zeta*, zeta0*, nu_D*). (n1), (2.2), (n5), (n6), (n4)"""
    t0 = chi*phi
    t1 = 2*t0
    t2 = dchi*phi**2
    t3 = math.sqrt(math.pi)
    t4 = M + gamma
    t5 = (alpha0 + 1)/(M + 1)
    t6 = chi0*t3*math.sqrt(t4)*t5*(((1.0/2.0))*omega + (1.0/2.0))/math.sqrt(M)
    p_star = t0*(alpha + 1) + 1
    beta = alpha*t1 + alpha*t2 + t1 + t2 + 1
    zeta_star = ((1.0/2.0))*math.sqrt(2)*chi*t3*(1 - alpha**2)
    zeta0_star = 2*t6*(1 - (1.0/2.0)*t4*t5/gamma)
    nu_D_star = t6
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
    t3 = math.sqrt(M)*t2/(math.sqrt(math.pi)*chi0*t0*math.sqrt(t1)*(((1.0/2.0))*omega + (1.0/2.0)))
    t4 = chi*phi
    t5 = 2*t4
    t6 = dchi*phi**2
    D0_star = gamma*t3
    DT_star = t3*(((1.0/2.0))*M*chi0*phi*t0*(omega + 1)**2/t2 - M*(t4*(alpha + 1) + 1) + gamma)
    D_star = t3*(-M*(alpha*t5 + alpha*t6 + t5 + t6 + 1) + dgamma*phi + dmu0*t0*t1/(2*M + 2))
    return (D0_star, DT_star, D_star)


@njit(cache=True)
def transport_sonine2(M, omega, phi, alpha, alpha0, gamma, dgamma, chi, dchi, chi0, dchi0, dmu0):
    """(D0*, D^T*, D*) in Sonine order 2. (a1)-(a12)"""
    t0 = omega + 1
    t1 = t0**2
    t2 = 1/gamma
    t3 = M*t2
    t4 = t3 + 1
    t5 = M + 1
    t6 = t5**(-2)
    t7 = 12*t6
    t8 = 1/t5
    t9 = 39*t8
    t10 = M**2
    t11 = gamma**(-2)
    t12 = t10*t11
    t13 = alpha0*t6
    t14 = 24*t13
    t15 = alpha0**2
    t16 = t15*t7
    t17 = 24*t3*t6
    t18 = t3*t8
    t19 = t13*t3
    t20 = alpha0*t8
    t21 = t20*t3
    t22 = 30*t12
    t23 = -alpha0*t9 + t12*t14 + t12*t16 + t12*t7 + 24*t12 + t14 + t15*t17 + t16 + t17 - 69*t18 + 48*t19 - t20*t22 - 69*t21 - t22*t8 + 68*t3 + t7 - t9 + 41
    t24 = alpha0 + 1
    t25 = t24**2*t6
    t26 = 1/M
    t27 = gamma*t26
    t28 = math.sqrt(math.pi)
    t29 = math.sqrt(2)
    t30 = t29*(1 - alpha**2)
    t31 = (1.0/math.sqrt(M))
    t32 = math.sqrt(gamma)
    t33 = (1.0/math.sqrt(t4))
    t34 = 8*t3
    t35 = 4*t6
    t36 = 13*t8
    t37 = 8*t13
    t38 = t15*t35
    t39 = t34*t6
    t40 = 4*t8
    t41 = alpha0*t40
    t42 = t0*t33
    t43 = t28*t31
    t44 = t42*t43
    t45 = chi0*t24
    t46 = t45*t8
    t47 = ((1.0/4.0))*t46
    t48 = 1/(((1.0/32.0))*math.pi*chi0**2*t1*t23*t25*t27/t4 - t32*t44*t47*(-(1.0/2.0)*chi*t28*t3*t30 + ((1.0/8.0))*chi0*t0*t24*t28*t31*t32*t33*t8*(-alpha0*t36 + t12*t35 + t12*t37 + t12*t38 - t12*t40 - t12*t41 + t15*t39 - 17*t18 + 16*t19 - 17*t21 + t34 + t35 - t36 + t37 + t38 + t39 + 11)))
    t49 = math.sqrt(t4)**-3
    t50 = t0*t46*t49
    t51 = gamma**(-3)
    t52 = 9*alpha0
    t53 = M*t6
    t54 = 3*alpha0
    t55 = t10*t35 + t53*(-t52 - 1) + t6*(6*t15 + t54 + 1)
    t56 = phi*t1
    t57 = ((1.0/8.0))*t8
    t58 = alpha + 1
    t59 = 2*alpha
    t60 = chi*phi
    t61 = math.sqrt(M)**3/(chi*t58*((19.0/8.0) - (15.0/8.0)*alpha))
    t62 = t29*t61*(((3.0/8.0))*t58**2*t60*(t59 - 1) + 1)
    t63 = math.sqrt(gamma)**5
    t64 = t50*(t18 + t20 + t21 + t8 - 1)*(t3*t40 + t3*t41 + t40 + t41 + 1)/t63
    t65 = t44*t47*t63
    t66 = t42/t32
    t67 = 2*chi
    t68 = alpha*phi*t30*t61*(dchi*phi + t67)
    t69 = dchi*phi**2
    D0_star = ((1.0/16.0))*math.sqrt(gamma)**3*t23*t43*t48*t50
    DT_star = t48*(((1.0/16.0))*chi0*t0*t23*t24*t28*t31*t32*t49*t8*(((1.0/2.0))*M*t46*t56 - M*(t58*t60 + 1) + gamma + t47*t62*t66) - t65*(t10*t45*t51*t56*t57*(6*t25 + t27*(t55 - 4)) + t2 + ((3.0/16.0))*t62*t64))
    D_star = t48*(((1.0/16.0))*chi0*t0*t23*t24*t28*t31*t32*t49*t8*(-M*(alpha*t69 + phi*t67 + t59*t60 + t69 + 1) + dgamma*phi + dmu0*t24*(M + gamma)/(2*M + 2) - (3.0/32.0)*t46*t66*t68) - t65*(dgamma*phi*t11 + dmu0*t24*t26*t57*(3*M**3*t25*t51 + t12*t55 - 4*t3*t4 + t3*(10*t10*t6 + t53*(11 - t52) + t6*(3*t15 - t54 + 4))) - (9.0/128.0)*t64*t68))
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
