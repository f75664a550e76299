# GENERATED FILE - DO NOT EDIT.
# Emitted by tools/regenerate.py from the SymPy derivations
#   derivations/closures.py, derivations/contact_rule.py, derivations/equation_of_state.py, derivations/cooling_rates.py, derivations/temperature_ratio.py, derivations/first_sonine.py, derivations/thermal_diffusion_factor.py, derivations/second_sonine.py, derivations/collision_integrals.py, derivations/higher_sonine.py, derivations/tables/moments_d3.json
# through the template tools/templates/dimension_module.py.j2.
# sources-sha256: d919307b27d9209ad2d2f542bb15a430fb02a3f4e408d6f15c82fcbfe3ffbb22
# Regenerate with:  python -m tools.regenerate
"""Numeric kernels for d = 3 (hard spheres: Carnahan-Starling (7.2), BMCSL (7.3), (7.4)).

Every function is a numba ``@njit(cache=True)`` scalar kernel except ``evaluate``
and ``transport_block<N>`` (the Sonine orders solved in the kernel: one straight-line
body looped over a block of points, which the compiler vectorises). ``evaluate``
loops over flat parameter arrays and runs the whole chain
closures -> gamma (n4.1) -> d gamma/d phi (n7) -> transport (order 1, 2, 3, 4, 5, 6) -> Lambda (4).
The kinetic equation (revised or standard Enskog) decides one input of the
transport, the grad-n transfer slot: phi d(mu0/T)/dphi (revised, the paper's) or X(1/2) of
``transfer_standard`` (standard: chi0 at the midpoint); derivations/contact_rule.py.
The package reaches this module only through granseg.chain.
"""
import math

import numpy as np
from numba import njit

D = 3
#: Sonine orders emitted for this dimension.
ORDERS = (1, 2, 3, 4, 5, 6,)
#: Whether the closure provides the intruder chemical potential (needed by D* for phi > 0).
HAS_MU0 = True
#: The kinetic equations ``evaluate`` offers (standard_enskog=False is the first).
KINETIC_EQUATIONS = ("revised", "standard", )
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
def transfer_standard(phi, omega, chi0, dchi0):
    """X(1/2) = 2^d phi ((1+omega)/2)^d (chi0 + phi dchi0/2): the grad-n transfer coefficient of the standard Enskog equation (chi0 at the midpoint), in the slot of phi d(mu0/T)/dphi. (K6)"""
    dmu0 = ((1.0/2.0))*phi*(2*chi0 + dchi0*phi)*(omega + 1)**3
    return dmu0


@njit(cache=True)
def contact_transfer(phi, omega, chi0, dchi0, c):
    """X(c): the grad-n transfer coefficient with chi0 read at the fraction c of sigma12 from the intruder. (K6)"""
    X = phi*(omega + 1)**3*(c*dchi0*phi + chi0)
    return X


@njit(cache=True)
def consistent_contact(phi, omega, chi0, dchi0, dmu0):
    """c* with X(c*) = phi d(mu0/T)/dphi: the contact point of the revised equation. (K8)"""
    t0 = chi0*phi
    t1 = 3*t0
    c_star = -(-dmu0 + omega**3*t0 + omega**2*t1 + omega*t1 + t0)/(dchi0*phi**2*(omega + 1)**3)
    return c_star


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
def gamma_cubic(M, omega, alpha, alpha0, chi, chi0):
    """(p, q): (n4.1) is s**3 + p s + q = 0 in s = sqrt(M + gamma); the solver's start."""
    t0 = 2*M
    t1 = 1/(-alpha0 + t0 + 1)
    t2 = M + 1
    p = -t0*t1*t2
    q = 2*math.sqrt(2)*math.sqrt(M)**3*chi*t1*t2**2*(alpha - 1)*(alpha + 1)/(chi0*(alpha0 + 1)*(omega + 1)**2)
    return (p, q)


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


@njit(cache=True, error_model="numpy", fastmath={"contract"})
def transport_block3(x, out, n):
    """(D0*, D^T*, D*) in Sonine order 3 at points i < n: Galerkin solve behind (a1)-(a3), x: rows M, omega, phi, alpha, alpha0, gamma, dgamma, chi, dchi, chi0, dchi0, dmu0."""
    for i in range(n):
        M = x[0, i]
        omega = x[1, i]
        phi = x[2, i]
        alpha = x[3, i]
        alpha0 = x[4, i]
        gamma = x[5, i]
        dgamma = x[6, i]
        chi = x[7, i]
        dchi = x[8, i]
        chi0 = x[9, i]
        dchi0 = x[10, i]
        dmu0 = x[11, i]
        theta = M/gamma
        kappa = (1.0 + alpha0)/(1.0 + M)
        t0 = theta + 1
        t1 = math.sqrt(t0)
        t2 = 2*kappa
        t3 = math.sqrt(theta)**3
        t4 = math.sqrt(math.pi)
        t5 = ((1.0/2.0))*omega + (1.0/2.0)
        t6 = t4*t5**2
        t7 = t6/t3
        t8 = 1/t1
        t9 = chi0*kappa
        t10 = t8*t9
        t11 = (1.0/math.sqrt(t0)**3)
        t12 = t11*t7
        t13 = ((1.0/4.0))*t9
        t14 = math.sqrt(2)*t4
        t15 = chi*t14*(alpha - 1)*(alpha + 1)
        t16 = kappa**2
        t17 = t16*theta
        t18 = 2*chi0
        t19 = t18*t7
        t20 = 3*kappa
        t21 = 6*kappa
        t22 = kappa*theta
        t23 = t12*t18
        t24 = ((3.0/4.0))*kappa
        t25 = ((3.0/2.0))*kappa
        t26 = (1.0/math.sqrt(t0)**5)
        t27 = t19*t26
        t28 = 12*kappa
        t29 = kappa**4
        t30 = kappa**3
        t31 = ((35.0/4.0))*t15
        t32 = ((15.0/2.0))*kappa
        t33 = 30*kappa
        t34 = 45*kappa
        t35 = (1.0/math.sqrt(t0)**7)
        t36 = ((45.0/8.0))*kappa
        t37 = ((45.0/2.0))*kappa
        t38 = ((135.0/4.0))*kappa
        t39 = 1/theta
        t40 = ((3.0/2.0))*t39
        t41 = 2*theta
        t42 = chi*phi
        t43 = t41*t42
        t44 = math.pi*t39*t5**3
        t45 = ((1.0/2.0))*kappa
        t46 = -t45*theta - t45
        t47 = t18*t44
        t48 = 6*phi/math.pi
        t49 = ((15.0/4.0))*t39
        t50 = theta**2
        t51 = ((3.0/4.0))*t30
        t52 = kappa*(t24 + (-9.0/4.0)) + (3.0/2.0)
        t53 = t51*theta
        t54 = kappa*t52 + theta*(t16*(t25 + (-9.0/4.0)) + t53)
        t55 = t16*(kappa*(kappa*((75.0/16.0) - (15.0/16.0)*kappa) + (-15.0/2.0)) + (15.0/4.0))
        t56 = kappa**5*theta
        t57 = ((45.0/16.0))*kappa
        t58 = t57 + (-75.0/16.0)
        t59 = t55 + theta*(t30*(kappa*((75.0/8.0) - t57) + (-15.0/2.0)) + theta*(-t29*t58 - (15.0/16.0)*t56))
        t60 = dmu0*t40
        t61 = 4*t42*theta
        t62 = dchi*phi**2*t41
        t63 = dgamma*phi/gamma
        t64 = t6*math.sqrt(theta)
        t65 = t3*t6
        t66 = t18*t64
        t67 = t18*t65
        t68 = 6*alpha
        t69 = ((1.0/2.0))*alpha + (1.0/2.0)
        t70 = ((1.0/4.0))*t69
        t71 = 2*chi
        t72 = t14*t71
        t73 = ((3.0/2.0))*alpha
        t74 = ((1.0/8.0))*t69
        t75 = 60*alpha
        t76 = 45*alpha
        t77 = ((1.0/16.0))*t69
        t78 = math.pi*t71
        t79 = t69*(t73 - 3) + (3.0/2.0)
        t80 = t69*(t69*(15 - (15.0/4.0)*alpha) - 15) + (15.0/4.0)
        t81 = t69**2
        t82 = t78*t81
        t83 = 12*phi*(chi + ((1.0/2.0))*dchi*phi)
        A_0_0 = chi0*t1*t2*t7
        A_0_1 = -t10*t7
        A_0_2 = -t12*t13
        A_1_0 = -(5.0/2.0)*t15 - t19*t8*(kappa*(kappa*(t2 - 7) + (13.0/2.0)) + theta*(kappa*(kappa*(4*kappa + (-19.0/2.0)) + 5) + t17*(t2 + (-5.0/2.0))))
        A_1_1 = -t23*(kappa*(kappa*((21.0/2.0) - t20) + (-49.0/4.0)) + theta*(kappa*(kappa*((75.0/4.0) - t21) + (-41.0/2.0)) + t22*(kappa*((33.0/4.0) - t20) + (-15.0/2.0))))
        A_1_2 = -t27*(kappa*(kappa*(t24 + (-21.0/8.0)) + (59.0/16.0)) + theta*(kappa*(kappa*(t25 + (-93.0/16.0)) + (67.0/8.0)) + t22*(kappa*(t24 + (-51.0/16.0)) + (21.0/4.0))))
        A_2_0 = -t23*(kappa*(kappa*(kappa*(kappa*(16 - t20) - 29) + (39.0/2.0)) + (-23.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*((103.0/2.0) - t28) - 72) + (141.0/4.0)) + (-7.0/2.0)) + theta*(t16*(kappa*(kappa*((117.0/2.0) - 18*kappa) - 57) + (63.0/4.0)) + theta*(t29*theta*((7.0/2.0) - t20) + t30*(kappa*((53.0/2.0) - t28) - 14)))))
        A_2_1 = -t27*(kappa*(kappa*(kappa*(kappa*(t32 - 40) + (159.0/2.0)) + (-293.0/4.0)) + (479.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t33 + (-565.0/4.0)) + 252) + (-1705.0/8.0)) + (319.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t34 + (-735.0/4.0)) + (573.0/2.0)) + (-1707.0/8.0)) + (273.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t33 + (-415.0/4.0)) + 135) + (-329.0/4.0)) + (35.0/2.0)) + t17*(kappa*(kappa*(t32 + (-85.0/4.0)) + 21) + (-35.0/4.0)))))) - t31
        A_2_2 = -t19*t35*(kappa*(kappa*(kappa*(kappa*(30 - t36) + (-519.0/8.0)) + (1173.0/16.0)) + (-2809.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*((1845.0/16.0) - t37) - 243) + (8619.0/32.0)) + (-2537.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*((2655.0/16.0) - t38) + (-2703.0/8.0)) + (11673.0/32.0)) + (-1671.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*((1695.0/16.0) - t37) + (-825.0/4.0)) + (1707.0/8.0)) + (-469.0/4.0)) + t22*(kappa*(kappa*(kappa*((405.0/16.0) - t36) + (-93.0/2.0)) + (357.0/8.0)) + (-175.0/8.0))))))
        sB_0 = -t40
        sB_1 = 0.0
        sB_2 = 0.0
        sA_0 = t40*(alpha*t43 + t43 + theta - 1) + t48*(t44*t9 + t46*t47)
        sA_1 = t48*(t47*t54 - t47*(kappa*t52 - t50*t51)) + t49
        sA_2 = t48*(t47*t59 - t47*(t50*(t29*t58 + ((15.0/8.0))*t56) + t55))
        sC_0 = t40*(alpha*t61 + alpha*t62 + t61 + t62 - t63 + theta) + t46*t60
        sC_1 = t49*t63 + t54*t60
        sC_2 = t59*t60
        K_0_0 = t10*t64
        K_0_1 = t11*t13*t65
        K_1_0 = -t11*t66*(kappa*(kappa*(t20 + (-9.0/4.0)) + (-3.0/4.0)) + theta*(t16*(t21 + (-9.0/4.0)) + 3*t30*theta))
        K_1_1 = -t26*t67*(kappa*(kappa*(-t24 + (-9.0/16.0)) + (-9.0/16.0)) + theta*(t16*(-t25 + (-9.0/16.0)) - t53))
        K_2_0 = -t26*t66*(kappa*(kappa*(kappa*(kappa*((75.0/4.0) - t32) + (-15.0/2.0)) + (-15.0/8.0)) + (-15.0/16.0)) + theta*(t16*(kappa*(kappa*((225.0/4.0) - t33) - 15) + (-15.0/8.0)) + theta*(t30*(kappa*((225.0/4.0) - t34) + (-15.0/2.0)) + theta*(t29*((75.0/4.0) - t33) - (15.0/2.0)*t56))))
        K_2_1 = -t35*t67*(kappa*(kappa*(kappa*(kappa*(t36 + (-75.0/16.0)) + (-15.0/8.0)) + (-45.0/32.0)) + (-75.0/64.0)) + theta*(t16*(kappa*(kappa*(t37 + (-225.0/16.0)) + (-15.0/4.0)) + (-45.0/32.0)) + theta*(t30*(kappa*(t38 + (-225.0/16.0)) + (-15.0/8.0)) + theta*(t29*(t37 + (-75.0/16.0)) + ((45.0/8.0))*t56))))
        G_0_0 = -t72*(t70*(t69*((63.0/2.0) - t68) + (-161.0/4.0)) + t70*(t69*(t68 + (3.0/2.0)) + (-3.0/4.0)))
        G_0_1 = -t72*(t74*(t69*(-t73 + (-21.0/8.0)) + (-9.0/16.0)) + t74*(t69*(t73 + (-81.0/8.0)) + (277.0/16.0)))
        G_1_0 = -t31 - t72*(t74*(t69*(t69*(t69*(90 - t75) - 30) + (-15.0/4.0)) + (-15.0/16.0)) + t74*(t69*(t69*(t69*(t75 - 430) + 774) + (-2363.0/4.0)) + (3127.0/16.0)))
        G_1_1 = -t72*(t77*(t69*(t69*(t69*((795.0/2.0) - t76) + (-1797.0/2.0)) + (15447.0/16.0)) + (-35229.0/64.0)) + t77*(t69*(t69*(t69*(t76 + (15.0/2.0)) + (-15.0/2.0)) + (-45.0/16.0)) + (-75.0/64.0)))
        gA_0 = t48*(2*math.pi*chi*t69*t79 - t69*t78*((3.0/8.0) - (9.0/8.0)*alpha)) + (15.0/4.0)
        gA_1 = t48*(t80*t82 - t82*(t69*(t69*(((15.0/8.0))*alpha + (15.0/8.0)) + (-15.0/2.0)) + (15.0/4.0)))
        gB_0 = t69*t79*t83
        gB_1 = t80*t81*t83
        gp0 = 1.0/G_0_0
        gf1_0 = G_1_0*gp0
        ga1_1_0 = G_1_1 - gf1_0*G_0_1
        gb0_1_0 = gA_1 - gf1_0*gA_0
        gb1_1_0 = gB_1 - gf1_0*gB_0
        gp1 = 1.0/ga1_1_0
        gx0_1 = gb0_1_0*gp1
        gx1_1 = gb1_1_0*gp1
        gx0_0 = (gA_0 - G_0_1*gx0_1)*gp0
        gx1_0 = (gB_0 - G_0_1*gx1_1)*gp0
        rA_0 = sA_0 - K_0_0*gx0_0 - K_0_1*gx0_1
        rA_1 = sA_1 - K_1_0*gx0_0 - K_1_1*gx0_1
        rA_2 = sA_2 - K_2_0*gx0_0 - K_2_1*gx0_1
        rC_0 = sC_0 - K_0_0*gx1_0 - K_0_1*gx1_1
        rC_1 = sC_1 - K_1_0*gx1_0 - K_1_1*gx1_1
        rC_2 = sC_2 - K_2_0*gx1_0 - K_2_1*gx1_1
        ap0 = 1.0/A_0_0
        af1_0 = A_1_0*ap0
        aa1_1_0 = A_1_1 - af1_0*A_0_1
        aa1_2_0 = A_1_2 - af1_0*A_0_2
        ab0_1_0 = sB_1 - af1_0*sB_0
        ab1_1_0 = rA_1 - af1_0*rA_0
        ab2_1_0 = rC_1 - af1_0*rC_0
        af2_0 = A_2_0*ap0
        aa2_1_0 = A_2_1 - af2_0*A_0_1
        aa2_2_0 = A_2_2 - af2_0*A_0_2
        ab0_2_0 = sB_2 - af2_0*sB_0
        ab1_2_0 = rA_2 - af2_0*rA_0
        ab2_2_0 = rC_2 - af2_0*rC_0
        ap1 = 1.0/aa1_1_0
        af2_1 = aa2_1_0*ap1
        aa2_2_1 = aa2_2_0 - af2_1*aa1_2_0
        ab0_2_1 = ab0_2_0 - af2_1*ab0_1_0
        ab1_2_1 = ab1_2_0 - af2_1*ab1_1_0
        ab2_2_1 = ab2_2_0 - af2_1*ab2_1_0
        ap2 = 1.0/aa2_2_1
        ax0_2 = ab0_2_1*ap2
        ax1_2 = ab1_2_1*ap2
        ax2_2 = ab2_2_1*ap2
        ax0_1 = (ab0_1_0 - aa1_2_0*ax0_2)*ap1
        ax1_1 = (ab1_1_0 - aa1_2_0*ax1_2)*ap1
        ax2_1 = (ab2_1_0 - aa1_2_0*ax2_2)*ap1
        ax0_0 = (sB_0 - A_0_1*ax0_1 - A_0_2*ax0_2)*ap0
        ax1_0 = (rA_0 - A_0_1*ax1_1 - A_0_2*ax1_2)*ap0
        ax2_0 = (rC_0 - A_0_1*ax2_1 - A_0_2*ax2_2)*ap0
        D0_star = -gamma*ax0_0
        DT_star = -gamma*ax1_0
        D_star = -gamma*ax2_0
        out[0, i] = D0_star
        out[1, i] = DT_star
        out[2, i] = D_star


@njit(cache=True)
def transport_sonine3(M, omega, phi, alpha, alpha0, gamma, dgamma, chi, dchi, chi0, dchi0, dmu0):
    """(D0*, D^T*, D*) in Sonine order 3 at one point (transport_block3)."""
    x = np.empty((12, 1))
    r = np.empty((3, 1))
    x[0, 0] = M
    x[1, 0] = omega
    x[2, 0] = phi
    x[3, 0] = alpha
    x[4, 0] = alpha0
    x[5, 0] = gamma
    x[6, 0] = dgamma
    x[7, 0] = chi
    x[8, 0] = dchi
    x[9, 0] = chi0
    x[10, 0] = dchi0
    x[11, 0] = dmu0
    _ = transport_block3(x, r, 1)
    return (r[0, 0], r[1, 0], r[2, 0])


@njit(cache=True, error_model="numpy", fastmath={"contract"})
def transport_block4(x, out, n):
    """(D0*, D^T*, D*) in Sonine order 4 at points i < n: Galerkin solve behind (a1)-(a3), x: rows M, omega, phi, alpha, alpha0, gamma, dgamma, chi, dchi, chi0, dchi0, dmu0."""
    for i in range(n):
        M = x[0, i]
        omega = x[1, i]
        phi = x[2, i]
        alpha = x[3, i]
        alpha0 = x[4, i]
        gamma = x[5, i]
        dgamma = x[6, i]
        chi = x[7, i]
        dchi = x[8, i]
        chi0 = x[9, i]
        dchi0 = x[10, i]
        dmu0 = x[11, i]
        theta = M/gamma
        kappa = (1.0 + alpha0)/(1.0 + M)
        t0 = theta + 1
        t1 = math.sqrt(t0)
        t2 = 2*kappa
        t3 = math.sqrt(theta)**3
        t4 = math.sqrt(math.pi)
        t5 = ((1.0/2.0))*omega + (1.0/2.0)
        t6 = t4*t5**2
        t7 = t6/t3
        t8 = chi0*t7
        t9 = 1/t1
        t10 = chi0*kappa
        t11 = t10*t9
        t12 = (1.0/math.sqrt(t0)**3)
        t13 = ((1.0/4.0))*kappa
        t14 = t12*t13
        t15 = (1.0/math.sqrt(t0)**5)
        t16 = ((1.0/8.0))*kappa
        t17 = t15*t16
        t18 = math.sqrt(2)*t4
        t19 = chi*t18*(alpha - 1)*(alpha + 1)
        t20 = kappa**2
        t21 = t20*theta
        t22 = 4*kappa
        t23 = 2*chi0
        t24 = t23*t7
        t25 = 3*kappa
        t26 = 6*kappa
        t27 = kappa*theta
        t28 = t12*t24
        t29 = ((3.0/4.0))*kappa
        t30 = ((3.0/2.0))*kappa
        t31 = t15*t24
        t32 = (1.0/math.sqrt(t0)**7)
        t33 = t24*t32
        t34 = 12*kappa
        t35 = kappa**4
        t36 = t35*theta
        t37 = kappa**3
        t38 = ((35.0/4.0))*t19
        t39 = ((15.0/2.0))*kappa
        t40 = 30*kappa
        t41 = 45*kappa
        t42 = ((45.0/8.0))*kappa
        t43 = ((45.0/2.0))*kappa
        t44 = ((135.0/4.0))*kappa
        t45 = ((15.0/16.0))*kappa
        t46 = ((15.0/4.0))*kappa
        t47 = (1.0/math.sqrt(t0)**9)
        t48 = t24*t47
        t49 = 24*kappa
        t50 = 60*kappa
        t51 = kappa**6
        t52 = kappa**5
        t53 = 14*kappa
        t54 = 84*kappa
        t55 = 210*kappa
        t56 = 280*kappa
        t57 = ((315.0/16.0))*t19
        t58 = ((35.0/2.0))*kappa
        t59 = 105*kappa
        t60 = ((525.0/2.0))*kappa
        t61 = 350*kappa
        t62 = (1.0/math.sqrt(t0)**11)
        t63 = ((35.0/4.0))*kappa
        t64 = ((105.0/2.0))*kappa
        t65 = ((525.0/4.0))*kappa
        t66 = 175*kappa
        t67 = 1/theta
        t68 = ((3.0/2.0))*t67
        t69 = 2*theta
        t70 = chi*phi
        t71 = t69*t70
        t72 = math.pi*t5**3*t67
        t73 = ((1.0/2.0))*kappa
        t74 = -t73*theta - t73
        t75 = t23*t72
        t76 = 6*phi/math.pi
        t77 = ((15.0/4.0))*t67
        t78 = theta**2
        t79 = ((3.0/4.0))*t37
        t80 = kappa*(t29 + (-9.0/4.0)) + (3.0/2.0)
        t81 = t79*theta
        t82 = kappa*t80 + theta*(t20*(t30 + (-9.0/4.0)) + t81)
        t83 = t20*(kappa*(kappa*((75.0/16.0) - t45) + (-15.0/2.0)) + (15.0/4.0))
        t84 = t52*theta
        t85 = ((45.0/16.0))*kappa
        t86 = t85 + (-75.0/16.0)
        t87 = ((15.0/16.0))*t84
        t88 = t83 + theta*(t37*(kappa*((75.0/8.0) - t85) + (-15.0/2.0)) + theta*(-t35*t86 - t87))
        t89 = t37*(kappa*(kappa*(kappa*(((35.0/32.0))*kappa + (-245.0/32.0)) + (315.0/16.0)) + (-175.0/8.0)) + (35.0/4.0))
        t90 = ((105.0/16.0))*kappa + (-735.0/32.0)
        t91 = kappa**7*theta
        t92 = ((35.0/8.0))*kappa
        t93 = t89 + theta*(t35*(kappa*(kappa*(t92 + (-735.0/32.0)) + (315.0/8.0)) + (-175.0/8.0)) + theta*(t52*(kappa*t90 + (315.0/16.0)) + theta*(t51*(t92 + (-245.0/32.0)) + ((35.0/32.0))*t91)))
        t94 = dmu0*t68
        t95 = 4*t70*theta
        t96 = dchi*phi**2*t69
        t97 = dgamma*phi/gamma
        t98 = t6*math.sqrt(theta)
        t99 = chi0*t6
        t100 = math.sqrt(theta)**5
        t101 = t37*theta
        t102 = t23*t98
        t103 = t23*t6
        t104 = t103*t3
        t105 = t100*t103
        t106 = 6*alpha
        t107 = ((1.0/2.0))*alpha + (1.0/2.0)
        t108 = ((1.0/4.0))*t107
        t109 = 2*chi
        t110 = t109*t18
        t111 = ((3.0/2.0))*alpha
        t112 = ((1.0/8.0))*t107
        t113 = ((1.0/4.0))*alpha
        t114 = ((1.0/16.0))*t107
        t115 = 60*alpha
        t116 = 45*alpha
        t117 = ((15.0/2.0))*alpha
        t118 = ((1.0/32.0))*t107
        t119 = 448*alpha
        t120 = 560*alpha
        t121 = 280*alpha
        t122 = ((1.0/64.0))*t107
        t123 = math.pi*t109
        t124 = t107*(t111 - 3) + (3.0/2.0)
        t125 = t107*(t107*(15 - (15.0/4.0)*alpha) - 15) + (15.0/4.0)
        t126 = t107**2
        t127 = t123*t126
        t128 = ((35.0/4.0))*alpha
        t129 = t107**3
        t130 = t107*(t107*(t107*(t128 + (-105.0/2.0)) + (315.0/4.0)) + (-175.0/4.0)) + (35.0/4.0)
        t131 = 12*phi*(chi + ((1.0/2.0))*dchi*phi)
        A_0_0 = t1*t2*t8
        A_0_1 = -t11*t7
        A_0_2 = -t14*t8
        A_0_3 = -t17*t8
        A_1_0 = -(5.0/2.0)*t19 - t24*t9*(kappa*(kappa*(t2 - 7) + (13.0/2.0)) + theta*(kappa*(kappa*(t22 + (-19.0/2.0)) + 5) + t21*(t2 + (-5.0/2.0))))
        A_1_1 = -t28*(kappa*(kappa*((21.0/2.0) - t25) + (-49.0/4.0)) + theta*(kappa*(kappa*((75.0/4.0) - t26) + (-41.0/2.0)) + t27*(kappa*((33.0/4.0) - t25) + (-15.0/2.0))))
        A_1_2 = -t31*(kappa*(kappa*(t29 + (-21.0/8.0)) + (59.0/16.0)) + theta*(kappa*(kappa*(t30 + (-93.0/16.0)) + (67.0/8.0)) + t27*(kappa*(t29 + (-51.0/16.0)) + (21.0/4.0))))
        A_1_3 = -t33*(kappa*(kappa*(t16 + (-7.0/16.0)) + (23.0/32.0)) + theta*(kappa*(kappa*(t13 + (-37.0/32.0)) + (31.0/16.0)) + t27*(kappa*(t16 + (-23.0/32.0)) + (27.0/16.0))))
        A_2_0 = -t28*(kappa*(kappa*(kappa*(kappa*(16 - t25) - 29) + (39.0/2.0)) + (-23.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*((103.0/2.0) - t34) - 72) + (141.0/4.0)) + (-7.0/2.0)) + theta*(t20*(kappa*(kappa*((117.0/2.0) - 18*kappa) - 57) + (63.0/4.0)) + theta*(t36*((7.0/2.0) - t25) + t37*(kappa*((53.0/2.0) - t34) - 14)))))
        A_2_1 = -t31*(kappa*(kappa*(kappa*(kappa*(t39 - 40) + (159.0/2.0)) + (-293.0/4.0)) + (479.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t40 + (-565.0/4.0)) + 252) + (-1705.0/8.0)) + (319.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t41 + (-735.0/4.0)) + (573.0/2.0)) + (-1707.0/8.0)) + (273.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t40 + (-415.0/4.0)) + 135) + (-329.0/4.0)) + (35.0/2.0)) + t21*(kappa*(kappa*(t39 + (-85.0/4.0)) + 21) + (-35.0/4.0)))))) - t38
        A_2_2 = -t33*(kappa*(kappa*(kappa*(kappa*(30 - t42) + (-519.0/8.0)) + (1173.0/16.0)) + (-2809.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*((1845.0/16.0) - t43) - 243) + (8619.0/32.0)) + (-2537.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*((2655.0/16.0) - t44) + (-2703.0/8.0)) + (11673.0/32.0)) + (-1671.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*((1695.0/16.0) - t43) + (-825.0/4.0)) + (1707.0/8.0)) + (-469.0/4.0)) + t27*(kappa*(kappa*(kappa*((405.0/16.0) - t42) + (-93.0/2.0)) + (357.0/8.0)) + (-175.0/8.0))))))
        A_2_3 = -t48*(kappa*(kappa*(kappa*(kappa*(t45 - 5) + (187.0/16.0)) + (-489.0/32.0)) + (1487.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t46 + (-665.0/32.0)) + (99.0/2.0)) + (-4209.0/64.0)) + (1615.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t42 + (-1035.0/32.0)) + (1269.0/16.0)) + (-6867.0/64.0)) + (2691.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t46 + (-715.0/32.0)) + (455.0/8.0)) + (-2547.0/32.0)) + (1017.0/16.0)) + t27*(kappa*(kappa*(kappa*(t45 + (-185.0/32.0)) + (123.0/8.0)) + (-729.0/32.0)) + (315.0/16.0))))))
        A_3_0 = -t31*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t22 - 29) + (159.0/2.0)) - 100) + (215.0/4.0)) + (-57.0/8.0)) + (-11.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t49 + (-299.0/2.0)) + 345) + (-1425.0/4.0)) + (305.0/2.0)) + (-249.0/16.0)) + (-9.0/8.0)) + theta*(t20*(kappa*(kappa*(kappa*(kappa*(t50 + (-625.0/2.0)) + 585) + (-1875.0/4.0)) + (575.0/4.0)) + (-135.0/16.0)) + theta*(t37*(kappa*(kappa*(kappa*(80*kappa - 335) + 480) + (-1075.0/4.0)) + 45) + theta*(t35*(kappa*(kappa*(t50 - 190) + (375.0/2.0)) + (-225.0/4.0)) + theta*(t51*theta*(t22 + (-9.0/2.0)) + t52*(kappa*(t49 + (-103.0/2.0)) + 27)))))))
        A_3_1 = -t33*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((203.0/2.0) - t53) + (-1167.0/4.0)) + 422) + (-2549.0/8.0)) + (1803.0/16.0)) + (-337.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2191.0/4.0) - t54) + (-2841.0/2.0)) + (14931.0/8.0)) + (-5155.0/4.0)) + (13305.0/32.0)) + (-555.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((4865.0/4.0) - t55) - 2805) + (26265.0/8.0)) + (-16105.0/8.0)) + (18123.0/32.0)) + (-621.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2835.0/2.0) - t56) - 2850) + (23095.0/8.0)) + (-2995.0/2.0)) + (2673.0/8.0)) + (-63.0/4.0)) + theta*(t20*(kappa*(kappa*(kappa*(kappa*(910 - t55) + (-6195.0/4.0)) + (10365.0/8.0)) + (-1035.0/2.0)) + (567.0/8.0)) + theta*(t36*(kappa*(kappa*((161.0/4.0) - t53) + (-81.0/2.0)) + (63.0/4.0)) + t37*(kappa*(kappa*(kappa*((1211.0/4.0) - t54) + (-831.0/2.0)) + (1053.0/4.0)) - 63)))))))
        A_3_2 = -t48*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t58 + (-1015.0/8.0)) + (6105.0/16.0)) + (-1235.0/2.0)) + (18469.0/32.0)) + (-19563.0/64.0)) + (10307.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t59 + (-11445.0/16.0)) + (16335.0/8.0)) + (-101235.0/32.0)) + (45555.0/16.0)) + (-186759.0/128.0)) + (23793.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t60 + (-26775.0/16.0)) + (36045.0/8.0)) + (-212025.0/32.0)) + (181845.0/32.0)) + (-356481.0/128.0)) + (21639.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t61 + (-16625.0/8.0)) + 5235) + (-231125.0/32.0)) + (46495.0/8.0)) + (-42783.0/16.0)) + (4797.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t60 + (-5775.0/4.0)) + (53865.0/16.0)) + (-137175.0/32.0)) + (6315.0/2.0)) + (-21087.0/16.0)) + (4095.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t59 + (-8505.0/16.0)) + (9045.0/8.0)) + (-10365.0/8.0)) + 837) + (-4725.0/16.0)) + (315.0/8.0)) + t21*(kappa*(kappa*(kappa*(kappa*(t58 + (-1295.0/16.0)) + (615.0/4.0)) + (-1215.0/8.0)) + (315.0/4.0)) + (-315.0/16.0)))))))) - t57
        A_3_3 = -t24*t62*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1015.0/16.0) - t63) + (-6375.0/32.0)) + (1415.0/4.0)) + (-24697.0/64.0)) + (33639.0/128.0)) + (-27161.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((11935.0/32.0) - t64) + (-18465.0/16.0)) + (129615.0/64.0)) + (-70015.0/32.0)) + (378489.0/256.0)) + (-75843.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((29225.0/32.0) - t65) + (-11115.0/4.0)) + (307725.0/64.0)) + (-328405.0/64.0)) + (878787.0/256.0)) + (-174303.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((19075.0/16.0) - t66) + (-14235.0/4.0)) + (387375.0/64.0)) + (-101735.0/16.0)) + (268467.0/64.0)) + (-52549.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(875 - t65) + (-81795.0/32.0)) + (272325.0/64.0)) + (-70015.0/16.0)) + (181113.0/64.0)) + (-34695.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((10955.0/32.0) - t64) + (-15615.0/16.0)) + (50595.0/32.0)) + (-12619.0/8.0)) + (31617.0/32.0)) + (-5859.0/16.0)) + t27*(kappa*(kappa*(kappa*(kappa*(kappa*((1785.0/32.0) - t63) + (-2475.0/16.0)) + (7745.0/32.0)) + (-1845.0/8.0)) + (4347.0/32.0)) + (-735.0/16.0))))))))
        sB_0 = -t68
        sB_1 = 0.0
        sB_2 = 0.0
        sB_3 = 0.0
        sA_0 = t68*(alpha*t71 + t71 + theta - 1) + t76*(t10*t72 + t74*t75)
        sA_1 = t76*(t75*t82 - t75*(kappa*t80 - t78*t79)) + t77
        sA_2 = t76*(t75*t88 - t75*(t78*(t35*t86 + ((15.0/8.0))*t84) + t83))
        sA_3 = t76*(t75*t93 - t75*(t78*(t52*(-kappa*t90 + (-315.0/16.0)) + theta*(t51*((245.0/16.0) - t63) - (105.0/32.0)*t91)) + t89))
        sC_0 = t68*(alpha*t95 + alpha*t96 + t95 + t96 - t97 + theta) + t74*t94
        sC_1 = t77*t97 + t82*t94
        sC_2 = t88*t94
        sC_3 = t93*t94
        K_0_0 = t11*t98
        K_0_1 = t14*t3*t99
        K_0_2 = t100*t17*t99
        K_1_0 = -t102*t12*(kappa*(kappa*(t25 + (-9.0/4.0)) + (-3.0/4.0)) + theta*(3*t101 + t20*(t26 + (-9.0/4.0))))
        K_1_1 = -t104*t15*(kappa*(kappa*(-t29 + (-9.0/16.0)) + (-9.0/16.0)) + theta*(t20*(-t30 + (-9.0/16.0)) - t81))
        K_1_2 = -t105*t32*(kappa*(kappa*(-t16 + (-9.0/32.0)) + (-15.0/32.0)) + theta*(-(1.0/8.0)*t101 + t20*(-t13 + (-9.0/32.0))))
        K_2_0 = -t102*t15*(kappa*(kappa*(kappa*(kappa*((75.0/4.0) - t39) + (-15.0/2.0)) + (-15.0/8.0)) + (-15.0/16.0)) + theta*(t20*(kappa*(kappa*((225.0/4.0) - t40) - 15) + (-15.0/8.0)) + theta*(t37*(kappa*((225.0/4.0) - t41) + (-15.0/2.0)) + theta*(t35*((75.0/4.0) - t40) - (15.0/2.0)*t84))))
        K_2_1 = -t104*t32*(kappa*(kappa*(kappa*(kappa*(t42 + (-75.0/16.0)) + (-15.0/8.0)) + (-45.0/32.0)) + (-75.0/64.0)) + theta*(t20*(kappa*(kappa*(t43 + (-225.0/16.0)) + (-15.0/4.0)) + (-45.0/32.0)) + theta*(t37*(kappa*(t44 + (-225.0/16.0)) + (-15.0/8.0)) + theta*(t35*(t43 + (-75.0/16.0)) + ((45.0/8.0))*t84))))
        K_2_2 = -t105*t47*(kappa*(kappa*(kappa*(kappa*(-t45 + (-25.0/32.0)) + (-15.0/16.0)) + (-75.0/64.0)) + (-175.0/128.0)) + theta*(t20*(kappa*(kappa*(-t46 + (-75.0/32.0)) + (-15.0/8.0)) + (-75.0/64.0)) + theta*(t37*(kappa*(-t42 + (-75.0/32.0)) + (-15.0/16.0)) + theta*(t35*(-t46 + (-25.0/32.0)) - t87))))
        K_3_0 = -t102*t32*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t53 + (-245.0/4.0)) + (315.0/4.0)) + (-175.0/8.0)) + (-35.0/8.0)) + (-63.0/32.0)) + (-35.0/32.0)) + theta*(t20*(kappa*(kappa*(kappa*(kappa*(t54 + (-1225.0/4.0)) + 315) + (-525.0/8.0)) + (-35.0/4.0)) + (-63.0/32.0)) + theta*(t37*(kappa*(kappa*(kappa*(t55 + (-1225.0/2.0)) + (945.0/2.0)) + (-525.0/8.0)) + (-35.0/8.0)) + theta*(t35*(kappa*(kappa*(t56 + (-1225.0/2.0)) + 315) + (-175.0/8.0)) + theta*(t52*(kappa*(t55 + (-1225.0/4.0)) + (315.0/4.0)) + theta*(t51*(t54 + (-245.0/4.0)) + 14*t91))))))
        K_3_1 = -t104*t47*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((735.0/16.0) - t58) + (-315.0/16.0)) + (-175.0/32.0)) + (-105.0/32.0)) + (-315.0/128.0)) + (-245.0/128.0)) + theta*(t20*(kappa*(kappa*(kappa*(kappa*((3675.0/16.0) - t59) + (-315.0/4.0)) + (-525.0/32.0)) + (-105.0/16.0)) + (-315.0/128.0)) + theta*(t37*(kappa*(kappa*(kappa*((3675.0/8.0) - t60) + (-945.0/8.0)) + (-525.0/32.0)) + (-105.0/32.0)) + theta*(t35*(kappa*(kappa*((3675.0/8.0) - t61) + (-315.0/4.0)) + (-175.0/32.0)) + theta*(t52*(kappa*((3675.0/16.0) - t60) + (-315.0/16.0)) + theta*(t51*((735.0/16.0) - t59) - (35.0/2.0)*t91))))))
        K_3_2 = -t105*t62*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t63 + (-245.0/32.0)) + (-105.0/32.0)) + (-175.0/64.0)) + (-175.0/64.0)) + (-735.0/256.0)) + (-735.0/256.0)) + theta*(t20*(kappa*(kappa*(kappa*(kappa*(t64 + (-1225.0/32.0)) + (-105.0/8.0)) + (-525.0/64.0)) + (-175.0/32.0)) + (-735.0/256.0)) + theta*(t37*(kappa*(kappa*(kappa*(t65 + (-1225.0/16.0)) + (-315.0/16.0)) + (-525.0/64.0)) + (-175.0/64.0)) + theta*(t35*(kappa*(kappa*(t66 + (-1225.0/16.0)) + (-105.0/8.0)) + (-175.0/64.0)) + theta*(t52*(kappa*(t65 + (-1225.0/32.0)) + (-105.0/32.0)) + theta*(t51*(t64 + (-245.0/32.0)) + ((35.0/4.0))*t91))))))
        G_0_0 = -t110*(t108*(t107*((63.0/2.0) - t106) + (-161.0/4.0)) + t108*(t107*(t106 + (3.0/2.0)) + (-3.0/4.0)))
        G_0_1 = -t110*(t112*(t107*(-t111 + (-21.0/8.0)) + (-9.0/16.0)) + t112*(t107*(t111 + (-81.0/8.0)) + (277.0/16.0)))
        G_0_2 = -t110*(t114*(t107*(-t113 + (-13.0/16.0)) + (-15.0/32.0)) + t114*(t107*(t113 + (-33.0/16.0)) + (139.0/32.0)))
        G_1_0 = -t110*(t112*(t107*(t107*(t107*(90 - t115) - 30) + (-15.0/4.0)) + (-15.0/16.0)) + t112*(t107*(t107*(t107*(t115 - 430) + 774) + (-2363.0/4.0)) + (3127.0/16.0))) - t38
        G_1_1 = -t110*(t114*(t107*(t107*(t107*((795.0/2.0) - t116) + (-1797.0/2.0)) + (15447.0/16.0)) + (-35229.0/64.0)) + t114*(t107*(t107*(t107*(t116 + (15.0/2.0)) + (-15.0/2.0)) + (-45.0/16.0)) + (-75.0/64.0)))
        G_1_2 = -t110*(t118*(t107*(t107*(t107*(-t117 + (-55.0/4.0)) + (-15.0/4.0)) + (-75.0/32.0)) + (-175.0/128.0)) + t118*(t107*(t107*(t107*(t117 + (-315.0/4.0)) + (851.0/4.0)) + (-9303.0/32.0)) + (29367.0/128.0)))
        G_2_0 = -t110*(t114*(t107*(t107*(t107*(t107*(t107*(4088 - t119) - 9372) + 10033) + (-11397.0/2.0)) + (23997.0/16.0)) + (-3193.0/32.0)) + t114*(t107*(t107*(t107*(t107*(t107*(t119 - 1512) + 1260) - 175) + (-35.0/2.0)) + (-63.0/16.0)) + (-35.0/32.0)))
        G_2_1 = -t110*(t118*(t107*(t107*(t107*(t107*(t107*(910 - t120) - 315) + (-175.0/4.0)) + (-105.0/8.0)) + (-315.0/64.0)) + (-245.0/128.0)) + t118*(t107*(t107*(t107*(t107*(t107*(t120 - 6090) + 16815) + (-93455.0/4.0)) + (151937.0/8.0)) + (-566823.0/64.0)) + (259001.0/128.0))) - t57
        G_2_2 = -t110*(t122*(t107*(t107*(t107*(t107*(t107*(3535 - t121) + (-22755.0/2.0)) + (154545.0/8.0)) + (-323961.0/16.0)) + (1705293.0/128.0)) + (-1330909.0/256.0)) + t122*(t107*(t107*(t107*(t107*(t107*(t121 + 35) + (-105.0/2.0)) + (-175.0/8.0)) + (-175.0/16.0)) + (-735.0/128.0)) + (-735.0/256.0)))
        gA_0 = t76*(2*math.pi*chi*t107*t124 - t107*t123*((3.0/8.0) - (9.0/8.0)*alpha)) + (15.0/4.0)
        gA_1 = t76*(t125*t127 - t127*(t107*(t107*(((15.0/8.0))*alpha + (15.0/8.0)) + (-15.0/2.0)) + (15.0/4.0)))
        gA_2 = t76*(2*math.pi*chi*t129*t130 - t123*t129*(t107*(t126*((175.0/8.0) - t128) + (-175.0/8.0)) + (35.0/4.0)))
        gB_0 = t107*t124*t131
        gB_1 = t125*t126*t131
        gB_2 = t129*t130*t131
        gp0 = 1.0/G_0_0
        gf1_0 = G_1_0*gp0
        ga1_1_0 = G_1_1 - gf1_0*G_0_1
        ga1_2_0 = G_1_2 - gf1_0*G_0_2
        gb0_1_0 = gA_1 - gf1_0*gA_0
        gb1_1_0 = gB_1 - gf1_0*gB_0
        gf2_0 = G_2_0*gp0
        ga2_1_0 = G_2_1 - gf2_0*G_0_1
        ga2_2_0 = G_2_2 - gf2_0*G_0_2
        gb0_2_0 = gA_2 - gf2_0*gA_0
        gb1_2_0 = gB_2 - gf2_0*gB_0
        gp1 = 1.0/ga1_1_0
        gf2_1 = ga2_1_0*gp1
        ga2_2_1 = ga2_2_0 - gf2_1*ga1_2_0
        gb0_2_1 = gb0_2_0 - gf2_1*gb0_1_0
        gb1_2_1 = gb1_2_0 - gf2_1*gb1_1_0
        gp2 = 1.0/ga2_2_1
        gx0_2 = gb0_2_1*gp2
        gx1_2 = gb1_2_1*gp2
        gx0_1 = (gb0_1_0 - ga1_2_0*gx0_2)*gp1
        gx1_1 = (gb1_1_0 - ga1_2_0*gx1_2)*gp1
        gx0_0 = (gA_0 - G_0_1*gx0_1 - G_0_2*gx0_2)*gp0
        gx1_0 = (gB_0 - G_0_1*gx1_1 - G_0_2*gx1_2)*gp0
        rA_0 = sA_0 - K_0_0*gx0_0 - K_0_1*gx0_1 - K_0_2*gx0_2
        rA_1 = sA_1 - K_1_0*gx0_0 - K_1_1*gx0_1 - K_1_2*gx0_2
        rA_2 = sA_2 - K_2_0*gx0_0 - K_2_1*gx0_1 - K_2_2*gx0_2
        rA_3 = sA_3 - K_3_0*gx0_0 - K_3_1*gx0_1 - K_3_2*gx0_2
        rC_0 = sC_0 - K_0_0*gx1_0 - K_0_1*gx1_1 - K_0_2*gx1_2
        rC_1 = sC_1 - K_1_0*gx1_0 - K_1_1*gx1_1 - K_1_2*gx1_2
        rC_2 = sC_2 - K_2_0*gx1_0 - K_2_1*gx1_1 - K_2_2*gx1_2
        rC_3 = sC_3 - K_3_0*gx1_0 - K_3_1*gx1_1 - K_3_2*gx1_2
        ap0 = 1.0/A_0_0
        af1_0 = A_1_0*ap0
        aa1_1_0 = A_1_1 - af1_0*A_0_1
        aa1_2_0 = A_1_2 - af1_0*A_0_2
        aa1_3_0 = A_1_3 - af1_0*A_0_3
        ab0_1_0 = sB_1 - af1_0*sB_0
        ab1_1_0 = rA_1 - af1_0*rA_0
        ab2_1_0 = rC_1 - af1_0*rC_0
        af2_0 = A_2_0*ap0
        aa2_1_0 = A_2_1 - af2_0*A_0_1
        aa2_2_0 = A_2_2 - af2_0*A_0_2
        aa2_3_0 = A_2_3 - af2_0*A_0_3
        ab0_2_0 = sB_2 - af2_0*sB_0
        ab1_2_0 = rA_2 - af2_0*rA_0
        ab2_2_0 = rC_2 - af2_0*rC_0
        af3_0 = A_3_0*ap0
        aa3_1_0 = A_3_1 - af3_0*A_0_1
        aa3_2_0 = A_3_2 - af3_0*A_0_2
        aa3_3_0 = A_3_3 - af3_0*A_0_3
        ab0_3_0 = sB_3 - af3_0*sB_0
        ab1_3_0 = rA_3 - af3_0*rA_0
        ab2_3_0 = rC_3 - af3_0*rC_0
        ap1 = 1.0/aa1_1_0
        af2_1 = aa2_1_0*ap1
        aa2_2_1 = aa2_2_0 - af2_1*aa1_2_0
        aa2_3_1 = aa2_3_0 - af2_1*aa1_3_0
        ab0_2_1 = ab0_2_0 - af2_1*ab0_1_0
        ab1_2_1 = ab1_2_0 - af2_1*ab1_1_0
        ab2_2_1 = ab2_2_0 - af2_1*ab2_1_0
        af3_1 = aa3_1_0*ap1
        aa3_2_1 = aa3_2_0 - af3_1*aa1_2_0
        aa3_3_1 = aa3_3_0 - af3_1*aa1_3_0
        ab0_3_1 = ab0_3_0 - af3_1*ab0_1_0
        ab1_3_1 = ab1_3_0 - af3_1*ab1_1_0
        ab2_3_1 = ab2_3_0 - af3_1*ab2_1_0
        ap2 = 1.0/aa2_2_1
        af3_2 = aa3_2_1*ap2
        aa3_3_2 = aa3_3_1 - af3_2*aa2_3_1
        ab0_3_2 = ab0_3_1 - af3_2*ab0_2_1
        ab1_3_2 = ab1_3_1 - af3_2*ab1_2_1
        ab2_3_2 = ab2_3_1 - af3_2*ab2_2_1
        ap3 = 1.0/aa3_3_2
        ax0_3 = ab0_3_2*ap3
        ax1_3 = ab1_3_2*ap3
        ax2_3 = ab2_3_2*ap3
        ax0_2 = (ab0_2_1 - aa2_3_1*ax0_3)*ap2
        ax1_2 = (ab1_2_1 - aa2_3_1*ax1_3)*ap2
        ax2_2 = (ab2_2_1 - aa2_3_1*ax2_3)*ap2
        ax0_1 = (ab0_1_0 - aa1_2_0*ax0_2 - aa1_3_0*ax0_3)*ap1
        ax1_1 = (ab1_1_0 - aa1_2_0*ax1_2 - aa1_3_0*ax1_3)*ap1
        ax2_1 = (ab2_1_0 - aa1_2_0*ax2_2 - aa1_3_0*ax2_3)*ap1
        ax0_0 = (sB_0 - A_0_1*ax0_1 - A_0_2*ax0_2 - A_0_3*ax0_3)*ap0
        ax1_0 = (rA_0 - A_0_1*ax1_1 - A_0_2*ax1_2 - A_0_3*ax1_3)*ap0
        ax2_0 = (rC_0 - A_0_1*ax2_1 - A_0_2*ax2_2 - A_0_3*ax2_3)*ap0
        D0_star = -gamma*ax0_0
        DT_star = -gamma*ax1_0
        D_star = -gamma*ax2_0
        out[0, i] = D0_star
        out[1, i] = DT_star
        out[2, i] = D_star


@njit(cache=True)
def transport_sonine4(M, omega, phi, alpha, alpha0, gamma, dgamma, chi, dchi, chi0, dchi0, dmu0):
    """(D0*, D^T*, D*) in Sonine order 4 at one point (transport_block4)."""
    x = np.empty((12, 1))
    r = np.empty((3, 1))
    x[0, 0] = M
    x[1, 0] = omega
    x[2, 0] = phi
    x[3, 0] = alpha
    x[4, 0] = alpha0
    x[5, 0] = gamma
    x[6, 0] = dgamma
    x[7, 0] = chi
    x[8, 0] = dchi
    x[9, 0] = chi0
    x[10, 0] = dchi0
    x[11, 0] = dmu0
    _ = transport_block4(x, r, 1)
    return (r[0, 0], r[1, 0], r[2, 0])


@njit(cache=True, error_model="numpy", fastmath={"contract"})
def transport_block5(x, out, n):
    """(D0*, D^T*, D*) in Sonine order 5 at points i < n: Galerkin solve behind (a1)-(a3), x: rows M, omega, phi, alpha, alpha0, gamma, dgamma, chi, dchi, chi0, dchi0, dmu0."""
    for i in range(n):
        M = x[0, i]
        omega = x[1, i]
        phi = x[2, i]
        alpha = x[3, i]
        alpha0 = x[4, i]
        gamma = x[5, i]
        dgamma = x[6, i]
        chi = x[7, i]
        dchi = x[8, i]
        chi0 = x[9, i]
        dchi0 = x[10, i]
        dmu0 = x[11, i]
        theta = M/gamma
        kappa = (1.0 + alpha0)/(1.0 + M)
        t0 = theta + 1
        t1 = math.sqrt(t0)
        t2 = 2*kappa
        t3 = math.sqrt(theta)**3
        t4 = math.sqrt(math.pi)
        t5 = ((1.0/2.0))*omega + (1.0/2.0)
        t6 = t4*t5**2
        t7 = t6/t3
        t8 = chi0*t7
        t9 = 1/t1
        t10 = chi0*kappa
        t11 = t10*t9
        t12 = (1.0/math.sqrt(t0)**3)
        t13 = ((1.0/4.0))*kappa
        t14 = t12*t13
        t15 = (1.0/math.sqrt(t0)**5)
        t16 = ((1.0/8.0))*kappa
        t17 = t15*t16
        t18 = (1.0/math.sqrt(t0)**7)
        t19 = t18*t7
        t20 = ((5.0/64.0))*t10
        t21 = math.sqrt(2)*t4
        t22 = chi*t21*(alpha - 1)*(alpha + 1)
        t23 = kappa**2
        t24 = t23*theta
        t25 = 4*kappa
        t26 = 2*chi0
        t27 = t26*t7
        t28 = 3*kappa
        t29 = 6*kappa
        t30 = kappa*theta
        t31 = t12*t27
        t32 = ((3.0/4.0))*kappa
        t33 = ((3.0/2.0))*kappa
        t34 = t15*t27
        t35 = t19*t26
        t36 = ((3.0/64.0))*kappa
        t37 = ((3.0/32.0))*kappa
        t38 = (1.0/math.sqrt(t0)**9)
        t39 = t27*t38
        t40 = 12*kappa
        t41 = kappa**4
        t42 = t41*theta
        t43 = kappa**3
        t44 = ((35.0/4.0))*t22
        t45 = ((15.0/2.0))*kappa
        t46 = 30*kappa
        t47 = 45*kappa
        t48 = ((45.0/8.0))*kappa
        t49 = ((45.0/2.0))*kappa
        t50 = ((135.0/4.0))*kappa
        t51 = ((15.0/16.0))*kappa
        t52 = ((15.0/4.0))*kappa
        t53 = ((15.0/128.0))*kappa
        t54 = ((15.0/32.0))*kappa
        t55 = ((45.0/64.0))*kappa
        t56 = (1.0/math.sqrt(t0)**11)
        t57 = t27*t56
        t58 = 24*kappa
        t59 = 60*kappa
        t60 = kappa**6
        t61 = t60*theta
        t62 = kappa**5
        t63 = 14*kappa
        t64 = 84*kappa
        t65 = 210*kappa
        t66 = 280*kappa
        t67 = ((315.0/16.0))*t22
        t68 = ((35.0/2.0))*kappa
        t69 = 105*kappa
        t70 = ((525.0/2.0))*kappa
        t71 = 350*kappa
        t72 = ((35.0/4.0))*kappa
        t73 = ((105.0/2.0))*kappa
        t74 = ((525.0/4.0))*kappa
        t75 = 175*kappa
        t76 = ((35.0/32.0))*kappa
        t77 = ((105.0/16.0))*kappa
        t78 = ((525.0/32.0))*kappa
        t79 = ((175.0/8.0))*kappa
        t80 = (1.0/math.sqrt(t0)**13)
        t81 = t27*t80
        t82 = 5*kappa
        t83 = 40*kappa
        t84 = 140*kappa
        t85 = kappa**8
        t86 = kappa**7
        t87 = 180*kappa
        t88 = 630*kappa
        t89 = 1260*kappa
        t90 = 1575*kappa
        t91 = ((315.0/8.0))*kappa
        t92 = 315*kappa
        t93 = ((2205.0/2.0))*kappa
        t94 = 2205*kappa
        t95 = ((11025.0/4.0))*kappa
        t96 = ((1155.0/32.0))*t22
        t97 = ((525.0/16.0))*kappa
        t98 = ((3675.0/4.0))*kappa
        t99 = ((3675.0/2.0))*kappa
        t100 = ((18375.0/8.0))*kappa
        t101 = (1.0/math.sqrt(t0)**15)
        t102 = ((1575.0/128.0))*kappa
        t103 = ((1575.0/16.0))*kappa
        t104 = ((11025.0/32.0))*kappa
        t105 = ((11025.0/16.0))*kappa
        t106 = ((55125.0/64.0))*kappa
        t107 = 1/theta
        t108 = ((3.0/2.0))*t107
        t109 = 2*theta
        t110 = chi*phi
        t111 = t109*t110
        t112 = math.pi*t107*t5**3
        t113 = ((1.0/2.0))*kappa
        t114 = -t113*theta - t113
        t115 = t112*t26
        t116 = 6*phi/math.pi
        t117 = ((15.0/4.0))*t107
        t118 = theta**2
        t119 = ((3.0/4.0))*t43
        t120 = kappa*(t32 + (-9.0/4.0)) + (3.0/2.0)
        t121 = t119*theta
        t122 = kappa*t120 + theta*(t121 + t23*(t33 + (-9.0/4.0)))
        t123 = t23*(kappa*(kappa*((75.0/16.0) - t51) + (-15.0/2.0)) + (15.0/4.0))
        t124 = t62*theta
        t125 = ((45.0/16.0))*kappa
        t126 = t125 + (-75.0/16.0)
        t127 = ((15.0/16.0))*t124
        t128 = t123 + theta*(t43*(kappa*((75.0/8.0) - t125) + (-15.0/2.0)) + theta*(-t126*t41 - t127))
        t129 = t43*(kappa*(kappa*(kappa*(t76 + (-245.0/32.0)) + (315.0/16.0)) + (-175.0/8.0)) + (35.0/4.0))
        t130 = t77 + (-735.0/32.0)
        t131 = t86*theta
        t132 = ((35.0/8.0))*kappa
        t133 = ((35.0/32.0))*t131
        t134 = t129 + theta*(t41*(kappa*(kappa*(t132 + (-735.0/32.0)) + (315.0/8.0)) + (-175.0/8.0)) + theta*(t62*(kappa*t130 + (315.0/16.0)) + theta*(t133 + t60*(t132 + (-245.0/32.0)))))
        t135 = t41*(kappa*(kappa*(kappa*(kappa*((2835.0/256.0) - (315.0/256.0)*kappa) + (-315.0/8.0)) + (2205.0/32.0)) + (-945.0/16.0)) + (315.0/16.0))
        t136 = t102 + (-8505.0/128.0)
        t137 = kappa**9*theta
        t138 = ((1575.0/256.0))*kappa
        t139 = t135 + theta*(t62*(kappa*(kappa*(kappa*((2835.0/64.0) - t138) + (-945.0/8.0)) + (2205.0/16.0)) + (-945.0/16.0)) + theta*(t60*(kappa*(-kappa*t136 + (-945.0/8.0)) + (2205.0/32.0)) + theta*(t86*(kappa*((2835.0/64.0) - t102) + (-315.0/8.0)) + theta*(-(315.0/256.0)*t137 + t85*((2835.0/256.0) - t138)))))
        t140 = dmu0*t108
        t141 = 4*t110*theta
        t142 = dchi*phi**2*t109
        t143 = dgamma*phi/gamma
        t144 = t6*math.sqrt(theta)
        t145 = chi0*t6
        t146 = math.sqrt(theta)**5
        t147 = math.sqrt(theta)**7
        t148 = t18*t6
        t149 = t43*theta
        t150 = t144*t26
        t151 = t26*t6
        t152 = t151*t3
        t153 = t148*t26
        t154 = t151*t38
        t155 = t151*t56
        t156 = t151*t80
        t157 = 6*alpha
        t158 = ((1.0/2.0))*alpha + (1.0/2.0)
        t159 = ((1.0/4.0))*t158
        t160 = 2*chi
        t161 = t160*t21
        t162 = ((3.0/2.0))*alpha
        t163 = ((1.0/8.0))*t158
        t164 = ((1.0/4.0))*alpha
        t165 = ((1.0/16.0))*t158
        t166 = ((3.0/32.0))*alpha
        t167 = ((1.0/32.0))*t158
        t168 = 60*alpha
        t169 = 45*alpha
        t170 = ((15.0/2.0))*alpha
        t171 = ((15.0/16.0))*alpha
        t172 = ((1.0/64.0))*t158
        t173 = 448*alpha
        t174 = 560*alpha
        t175 = 280*alpha
        t176 = 35*alpha
        t177 = ((1.0/128.0))*t158
        t178 = 2880*alpha
        t179 = 5040*alpha
        t180 = 4200*alpha
        t181 = 1575*alpha
        t182 = ((1.0/256.0))*t158
        t183 = math.pi*t160
        t184 = t158*(t162 - 3) + (3.0/2.0)
        t185 = t158*(t158*(15 - (15.0/4.0)*alpha) - 15) + (15.0/4.0)
        t186 = t158**2
        t187 = t183*t186
        t188 = ((35.0/4.0))*alpha
        t189 = t158**3
        t190 = t158*(t158*(t158*(t188 + (-105.0/2.0)) + (315.0/4.0)) + (-175.0/4.0)) + (35.0/4.0)
        t191 = t158**4
        t192 = t183*t191
        t193 = t158*(t158*(t158*(t158*((315.0/2.0) - (315.0/16.0)*alpha) - 315) + (2205.0/8.0)) + (-945.0/8.0)) + (315.0/16.0)
        t194 = 12*phi*(chi + ((1.0/2.0))*dchi*phi)
        A_0_0 = t1*t2*t8
        A_0_1 = -t11*t7
        A_0_2 = -t14*t8
        A_0_3 = -t17*t8
        A_0_4 = -t19*t20
        A_1_0 = -(5.0/2.0)*t22 - t27*t9*(kappa*(kappa*(t2 - 7) + (13.0/2.0)) + theta*(kappa*(kappa*(t25 + (-19.0/2.0)) + 5) + t24*(t2 + (-5.0/2.0))))
        A_1_1 = -t31*(kappa*(kappa*((21.0/2.0) - t28) + (-49.0/4.0)) + theta*(kappa*(kappa*((75.0/4.0) - t29) + (-41.0/2.0)) + t30*(kappa*((33.0/4.0) - t28) + (-15.0/2.0))))
        A_1_2 = -t34*(kappa*(kappa*(t32 + (-21.0/8.0)) + (59.0/16.0)) + theta*(kappa*(kappa*(t33 + (-93.0/16.0)) + (67.0/8.0)) + t30*(kappa*(t32 + (-51.0/16.0)) + (21.0/4.0))))
        A_1_3 = -t35*(kappa*(kappa*(t16 + (-7.0/16.0)) + (23.0/32.0)) + theta*(kappa*(kappa*(t13 + (-37.0/32.0)) + (31.0/16.0)) + t30*(kappa*(t16 + (-23.0/32.0)) + (27.0/16.0))))
        A_1_4 = -t39*(kappa*(kappa*(t36 + (-21.0/128.0)) + (79.0/256.0)) + theta*(kappa*(kappa*(t37 + (-129.0/256.0)) + (119.0/128.0)) + t30*(kappa*(t36 + (-87.0/256.0)) + (33.0/32.0))))
        A_2_0 = -t31*(kappa*(kappa*(kappa*(kappa*(16 - t28) - 29) + (39.0/2.0)) + (-23.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*((103.0/2.0) - t40) - 72) + (141.0/4.0)) + (-7.0/2.0)) + theta*(t23*(kappa*(kappa*((117.0/2.0) - 18*kappa) - 57) + (63.0/4.0)) + theta*(t42*((7.0/2.0) - t28) + t43*(kappa*((53.0/2.0) - t40) - 14)))))
        A_2_1 = -t34*(kappa*(kappa*(kappa*(kappa*(t45 - 40) + (159.0/2.0)) + (-293.0/4.0)) + (479.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t46 + (-565.0/4.0)) + 252) + (-1705.0/8.0)) + (319.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t47 + (-735.0/4.0)) + (573.0/2.0)) + (-1707.0/8.0)) + (273.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t46 + (-415.0/4.0)) + 135) + (-329.0/4.0)) + (35.0/2.0)) + t24*(kappa*(kappa*(t45 + (-85.0/4.0)) + 21) + (-35.0/4.0)))))) - t44
        A_2_2 = -t35*(kappa*(kappa*(kappa*(kappa*(30 - t48) + (-519.0/8.0)) + (1173.0/16.0)) + (-2809.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*((1845.0/16.0) - t49) - 243) + (8619.0/32.0)) + (-2537.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*((2655.0/16.0) - t50) + (-2703.0/8.0)) + (11673.0/32.0)) + (-1671.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*((1695.0/16.0) - t49) + (-825.0/4.0)) + (1707.0/8.0)) + (-469.0/4.0)) + t30*(kappa*(kappa*(kappa*((405.0/16.0) - t48) + (-93.0/2.0)) + (357.0/8.0)) + (-175.0/8.0))))))
        A_2_3 = -t39*(kappa*(kappa*(kappa*(kappa*(t51 - 5) + (187.0/16.0)) + (-489.0/32.0)) + (1487.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t52 + (-665.0/32.0)) + (99.0/2.0)) + (-4209.0/64.0)) + (1615.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t48 + (-1035.0/32.0)) + (1269.0/16.0)) + (-6867.0/64.0)) + (2691.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t52 + (-715.0/32.0)) + (455.0/8.0)) + (-2547.0/32.0)) + (1017.0/16.0)) + t30*(kappa*(kappa*(kappa*(t51 + (-185.0/32.0)) + (123.0/8.0)) + (-729.0/32.0)) + (315.0/16.0))))))
        A_2_4 = -t57*(kappa*(kappa*(kappa*(kappa*(t53 + (-5.0/8.0)) + (201.0/128.0)) + (-587.0/256.0)) + (2131.0/1024.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t54 + (-715.0/256.0)) + (117.0/16.0)) + (-5713.0/512.0)) + (2627.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t55 + (-1185.0/256.0)) + (1677.0/128.0)) + (-10635.0/512.0)) + (1293.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t54 + (-865.0/256.0)) + (675.0/64.0)) + (-1169.0/64.0)) + (583.0/32.0)) + t30*(kappa*(kappa*(kappa*(t53 + (-235.0/256.0)) + (51.0/16.0)) + (-407.0/64.0)) + (495.0/64.0))))))
        A_3_0 = -t34*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t25 - 29) + (159.0/2.0)) - 100) + (215.0/4.0)) + (-57.0/8.0)) + (-11.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t58 + (-299.0/2.0)) + 345) + (-1425.0/4.0)) + (305.0/2.0)) + (-249.0/16.0)) + (-9.0/8.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(t59 + (-625.0/2.0)) + 585) + (-1875.0/4.0)) + (575.0/4.0)) + (-135.0/16.0)) + theta*(t43*(kappa*(kappa*(kappa*(80*kappa - 335) + 480) + (-1075.0/4.0)) + 45) + theta*(t41*(kappa*(kappa*(t59 - 190) + (375.0/2.0)) + (-225.0/4.0)) + theta*(t61*(t25 + (-9.0/2.0)) + t62*(kappa*(t58 + (-103.0/2.0)) + 27)))))))
        A_3_1 = -t35*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((203.0/2.0) - t63) + (-1167.0/4.0)) + 422) + (-2549.0/8.0)) + (1803.0/16.0)) + (-337.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2191.0/4.0) - t64) + (-2841.0/2.0)) + (14931.0/8.0)) + (-5155.0/4.0)) + (13305.0/32.0)) + (-555.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((4865.0/4.0) - t65) - 2805) + (26265.0/8.0)) + (-16105.0/8.0)) + (18123.0/32.0)) + (-621.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2835.0/2.0) - t66) - 2850) + (23095.0/8.0)) + (-2995.0/2.0)) + (2673.0/8.0)) + (-63.0/4.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(910 - t65) + (-6195.0/4.0)) + (10365.0/8.0)) + (-1035.0/2.0)) + (567.0/8.0)) + theta*(t42*(kappa*(kappa*((161.0/4.0) - t63) + (-81.0/2.0)) + (63.0/4.0)) + t43*(kappa*(kappa*(kappa*((1211.0/4.0) - t64) + (-831.0/2.0)) + (1053.0/4.0)) - 63)))))))
        A_3_2 = -t39*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t68 + (-1015.0/8.0)) + (6105.0/16.0)) + (-1235.0/2.0)) + (18469.0/32.0)) + (-19563.0/64.0)) + (10307.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t69 + (-11445.0/16.0)) + (16335.0/8.0)) + (-101235.0/32.0)) + (45555.0/16.0)) + (-186759.0/128.0)) + (23793.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t70 + (-26775.0/16.0)) + (36045.0/8.0)) + (-212025.0/32.0)) + (181845.0/32.0)) + (-356481.0/128.0)) + (21639.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t71 + (-16625.0/8.0)) + 5235) + (-231125.0/32.0)) + (46495.0/8.0)) + (-42783.0/16.0)) + (4797.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t70 + (-5775.0/4.0)) + (53865.0/16.0)) + (-137175.0/32.0)) + (6315.0/2.0)) + (-21087.0/16.0)) + (4095.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t69 + (-8505.0/16.0)) + (9045.0/8.0)) + (-10365.0/8.0)) + 837) + (-4725.0/16.0)) + (315.0/8.0)) + t24*(kappa*(kappa*(kappa*(kappa*(t68 + (-1295.0/16.0)) + (615.0/4.0)) + (-1215.0/8.0)) + (315.0/4.0)) + (-315.0/16.0)))))))) - t67
        A_3_3 = -t57*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1015.0/16.0) - t72) + (-6375.0/32.0)) + (1415.0/4.0)) + (-24697.0/64.0)) + (33639.0/128.0)) + (-27161.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((11935.0/32.0) - t73) + (-18465.0/16.0)) + (129615.0/64.0)) + (-70015.0/32.0)) + (378489.0/256.0)) + (-75843.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((29225.0/32.0) - t74) + (-11115.0/4.0)) + (307725.0/64.0)) + (-328405.0/64.0)) + (878787.0/256.0)) + (-174303.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((19075.0/16.0) - t75) + (-14235.0/4.0)) + (387375.0/64.0)) + (-101735.0/16.0)) + (268467.0/64.0)) + (-52549.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(875 - t74) + (-81795.0/32.0)) + (272325.0/64.0)) + (-70015.0/16.0)) + (181113.0/64.0)) + (-34695.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((10955.0/32.0) - t73) + (-15615.0/16.0)) + (50595.0/32.0)) + (-12619.0/8.0)) + (31617.0/32.0)) + (-5859.0/16.0)) + t30*(kappa*(kappa*(kappa*(kappa*(kappa*((1785.0/32.0) - t72) + (-2475.0/16.0)) + (7745.0/32.0)) + (-1845.0/8.0)) + (4347.0/32.0)) + (-735.0/16.0))))))))
        A_3_4 = -t81*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t76 + (-1015.0/128.0)) + (6645.0/256.0)) + (-1595.0/32.0)) + (31429.0/512.0)) + (-51243.0/1024.0)) + (53927.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t77 + (-12425.0/256.0)) + (20595.0/128.0)) + (-159795.0/512.0)) + (99155.0/256.0)) + (-650787.0/2048.0)) + (172029.0/1024.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t78 + (-31675.0/256.0)) + (53295.0/128.0)) + (-418425.0/512.0)) + (524525.0/512.0)) + (-1733997.0/2048.0)) + (115515.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t79 + (-21525.0/128.0)) + (4605.0/8.0)) + (-587025.0/512.0)) + (186295.0/128.0)) + (-155643.0/128.0)) + (41785.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t78 + (-8225.0/64.0)) + (114765.0/256.0)) + (-465675.0/512.0)) + (9395.0/8.0)) + (-127407.0/128.0)) + (69465.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t77 + (-13405.0/256.0)) + (23865.0/128.0)) + (-24765.0/64.0)) + 512) + (-56859.0/128.0)) + (15741.0/64.0)) + t30*(kappa*(kappa*(kappa*(kappa*(kappa*(t76 + (-2275.0/256.0)) + (1035.0/32.0)) + (-4415.0/64.0)) + (3025.0/32.0)) + (-10989.0/128.0)) + (1617.0/32.0))))))))
        A_4_0 = -t35*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(46 - t82) - 170) + (637.0/2.0)) + (-2485.0/8.0)) + 140) + (-133.0/8.0)) + (-25.0/16.0)) + (-43.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((655.0/2.0) - t83) - 1064) + (6909.0/4.0)) - 1435) + (8645.0/16.0)) + (-105.0/2.0)) + (-127.0/32.0)) + (-11.0/16.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2009.0/2.0) - t84) - 2814) + (15435.0/4.0)) + (-10535.0/4.0)) + (12495.0/16.0)) + (-441.0/8.0)) + (-77.0/32.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*((3451.0/2.0) - t66) - 4060) + (9065.0/2.0)) + (-4795.0/2.0)) + (8015.0/16.0)) + (-77.0/4.0)) + theta*(t41*(kappa*(kappa*(kappa*(kappa*((3605.0/2.0) - t71) - 3430) + 2940) + (-8645.0/8.0)) + (1925.0/16.0)) + theta*(t62*(kappa*(kappa*(kappa*((2317.0/2.0) - t66) - 1680) + (3969.0/4.0)) + (-385.0/2.0)) + theta*(t60*(kappa*(kappa*((875.0/2.0) - t84) - 434) + (539.0/4.0)) + theta*(t85*theta*((11.0/2.0) - t82) + t86*(kappa*((169.0/2.0) - t83) - 44)))))))))
        A_4_1 = -t39*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t49 - 207) + 787) + (-6371.0/4.0)) + (29361.0/16.0)) - 1180) + (5927.0/16.0)) + (-1029.0/32.0)) + (-581.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t87 + (-6057.0/4.0)) + 5260) + (-77877.0/8.0)) + (20559.0/2.0)) + (-194255.0/32.0)) + (6987.0/4.0)) + (-8805.0/64.0)) + (-277.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t88 + (-19215.0/4.0)) + 15099) + (-202083.0/8.0)) + (192633.0/8.0)) + (-409005.0/32.0)) + (52305.0/16.0)) + (-14271.0/64.0)) + (-363.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t89 + (-34461.0/4.0)) + 24206) + (-72107.0/2.0)) + (121485.0/4.0)) + (-448985.0/32.0)) + (24217.0/8.0)) + (-5247.0/32.0)) + (-99.0/16.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t90 + (-38115.0/4.0)) + 23555) + (-122325.0/4.0)) + (352905.0/16.0)) + (-269075.0/32.0)) + (11055.0/8.0)) + (-1485.0/32.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*(t89 + (-26523.0/4.0)) + 14112) + (-123837.0/8.0)) + (36309.0/4.0)) + (-20625.0/8.0)) + (495.0/2.0)) + theta*(t41*(kappa*(kappa*(kappa*(kappa*(t88 + (-11277.0/4.0)) + 5005) + (-35287.0/8.0)) + (7623.0/4.0)) + (-2475.0/8.0)) + theta*(t61*(kappa*(kappa*(t49 + (-261.0/4.0)) + 66) + (-99.0/4.0)) + t62*(kappa*(kappa*(kappa*(t87 + (-2655.0/4.0)) + 934) + (-2409.0/4.0)) + (297.0/2.0))))))))))
        A_4_2 = -t57*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1449.0/4.0) - t91) + (-5663.0/4.0)) + (49063.0/16.0)) + (-256875.0/64.0)) + (6451.0/2.0)) + (-97567.0/64.0)) + (46869.0/128.0)) + (-25589.0/1024.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((43533.0/16.0) - t92) - 10031) + (659323.0/32.0)) + (-205605.0/8.0)) + (2529487.0/128.0)) + (-143387.0/16.0)) + (528327.0/256.0)) + (-17077.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((142443.0/16.0) - t93) + (-123249.0/4.0)) + (1908893.0/32.0)) + (-2251725.0/32.0)) + (6564717.0/128.0)) + (-1412215.0/64.0)) + (1229541.0/256.0)) + (-18411.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((265041.0/16.0) - t94) + (-107009.0/2.0)) + (1550213.0/16.0)) + (-1712025.0/16.0)) + (9341509.0/128.0)) + (-937547.0/32.0)) + (376773.0/64.0)) + (-10131.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((306495.0/16.0) - t95) + (-229285.0/4.0)) + (769055.0/8.0)) + (-6275955.0/64.0)) + (7864855.0/128.0)) + (-358685.0/16.0)) + (255255.0/64.0)) + (-11385.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((225351.0/16.0) - t94) - 38682) + (1897231.0/32.0)) + (-876855.0/16.0)) + (245379.0/8.0)) + (-38863.0/4.0)) + (44847.0/32.0)) + (-693.0/16.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((102753.0/16.0) - t93) + (-63959.0/4.0)) + (703493.0/32.0)) + (-143115.0/8.0)) + (68277.0/8.0)) + (-17127.0/8.0)) + (6237.0/32.0)) + theta*(t42*(kappa*(kappa*(kappa*(kappa*((2961.0/16.0) - t91) - 357) + (2849.0/8.0)) + (-1485.0/8.0)) + (693.0/16.0)) + t43*(kappa*(kappa*(kappa*(kappa*(kappa*((26523.0/16.0) - t92) + (-7357.0/2.0)) + (35287.0/8.0)) + (-12045.0/4.0)) + (17919.0/16.0)) + (-693.0/4.0))))))))))
        A_4_3 = -t81*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t97 + (-2415.0/8.0)) + (9695.0/8.0)) + (-89215.0/32.0)) + (517665.0/128.0)) - 3820) + (298051.0/128.0)) + (-221577.0/256.0)) + (344987.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t70 + (-74445.0/32.0)) + (18095.0/2.0)) + (-1296365.0/64.0)) + (459135.0/16.0)) + (-6795835.0/256.0)) + (508231.0/32.0)) + (-2971677.0/512.0)) + (284203.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t98 + (-250635.0/32.0)) + (235515.0/8.0)) + (-4092235.0/64.0)) + (5641125.0/64.0)) + (-20361585.0/256.0)) + (5952545.0/128.0)) + (-8515623.0/512.0)) + (796095.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t99 + (-481425.0/32.0)) + (218015.0/4.0)) - 114415) + (4888345.0/32.0)) + (-34239045.0/256.0)) + (4861441.0/64.0)) + (-6761845.0/256.0)) + (612215.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t100 + (-576975.0/32.0)) + (502075.0/8.0)) + (-4055975.0/32.0)) + (20855345.0/128.0)) + (-35174775.0/256.0)) + (4808885.0/64.0)) + (-6436895.0/256.0)) + (556325.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t99 + (-441735.0/32.0)) + 45990) + (-5686205.0/64.0)) + (3491005.0/32.0)) + (-5612805.0/64.0)) + (728977.0/16.0)) + (-923263.0/64.0)) + (73953.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t98 + (-210945.0/32.0)) + (167405.0/8.0)) + (-2456615.0/64.0)) + (1425025.0/32.0)) + (-2150615.0/64.0)) + (259523.0/16.0)) + (-301389.0/64.0)) + (21021.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t70 + (-57435.0/32.0)) + (21595.0/4.0)) + (-297955.0/32.0)) + (160735.0/16.0)) + (-222145.0/32.0)) + (23925.0/8.0)) + (-23793.0/32.0)) + (1155.0/16.0)) + t24*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t97 + (-6825.0/32.0)) + (2415.0/4.0)) + (-30905.0/32.0)) + (15125.0/16.0)) + (-18315.0/32.0)) + (1617.0/8.0)) + (-1155.0/32.0)))))))))) - t96
        A_4_4 = -t101*t27*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((7245.0/64.0) - t102) + (-29855.0/64.0)) + (289975.0/256.0)) + (-1833495.0/1024.0)) + (61405.0/32.0)) + (-1437487.0/1024.0)) + (1404789.0/2048.0)) + (-3425129.0/16384.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((229005.0/256.0) - t103) + (-58415.0/16.0)) + (4503135.0/512.0)) + (-1767705.0/128.0)) + (30137935.0/2048.0)) + (-2742267.0/256.0)) + (21349131.0/4096.0)) + (-3240265.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((791595.0/256.0) - t104) + (-799365.0/64.0)) + (15269625.0/512.0)) + (-23791845.0/512.0)) + (100722285.0/2048.0)) + (-36437955.0/1024.0)) + (70554801.0/4096.0)) + (-2663319.0/512.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1563345.0/256.0) - t105) + (-780605.0/32.0)) + (14763455.0/256.0)) + (-22796865.0/256.0)) + (191449245.0/2048.0)) + (-34372527.0/512.0)) + (16529361.0/512.0)) + (-2480255.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1929375.0/256.0) - t106) + (-1903825.0/64.0)) + (4450425.0/64.0)) + (-108789975.0/1024.0)) + (226127775.0/2048.0)) + (-10053945.0/128.0)) + (19173675.0/512.0)) + (-5704375.0/512.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1523655.0/256.0) - t105) + (-185535.0/8.0)) + (27404475.0/512.0)) + (-20669355.0/256.0)) + (662895.0/8.0)) + (-1862991.0/32.0)) + (7022073.0/256.0)) + (-1032603.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((751905.0/256.0) - t104) + (-722435.0/64.0)) + (13144985.0/512.0)) + (-2440515.0/64.0)) + (616045.0/16.0)) + (-1702073.0/64.0)) + (3153051.0/256.0)) + (-227535.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((211995.0/256.0) - t103) + (-100345.0/32.0)) + (448875.0/64.0)) + (-327045.0/32.0)) + (1292285.0/128.0)) + (-217635.0/32.0)) + (196119.0/64.0)) + (-27489.0/32.0)) + t30*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((26145.0/256.0) - t102) + (-3045.0/8.0)) + (53445.0/64.0)) + (-76035.0/64.0)) + (145695.0/128.0)) + (-11781.0/16.0)) + (20097.0/64.0)) + (-10395.0/128.0))))))))))
        sB_0 = -t108
        sB_1 = 0.0
        sB_2 = 0.0
        sB_3 = 0.0
        sB_4 = 0.0
        sA_0 = t108*(alpha*t111 + t111 + theta - 1) + t116*(t10*t112 + t114*t115)
        sA_1 = t116*(t115*t122 - t115*(kappa*t120 - t118*t119)) + t117
        sA_2 = t116*(t115*t128 - t115*(t118*(((15.0/8.0))*t124 + t126*t41) + t123))
        sA_3 = t116*(t115*t134 - t115*(t118*(t62*(-kappa*t130 + (-315.0/16.0)) + theta*(-(105.0/32.0)*t131 + t60*((245.0/16.0) - t72))) + t129))
        sA_4 = t116*(t115*t139 - t115*(t118*(t60*(kappa*(kappa*t136 + (945.0/8.0)) + (-2205.0/32.0)) + theta*(t86*(kappa*(((1575.0/64.0))*kappa + (-2835.0/32.0)) + (315.0/4.0)) + theta*(((315.0/64.0))*t137 + t85*(((4725.0/256.0))*kappa + (-8505.0/256.0))))) + t135))
        sC_0 = t108*(alpha*t141 + alpha*t142 + t141 + t142 - t143 + theta) + t114*t140
        sC_1 = t117*t143 + t122*t140
        sC_2 = t128*t140
        sC_3 = t134*t140
        sC_4 = t139*t140
        K_0_0 = t11*t144
        K_0_1 = t14*t145*t3
        K_0_2 = t145*t146*t17
        K_0_3 = t147*t148*t20
        K_1_0 = -t12*t150*(kappa*(kappa*(t28 + (-9.0/4.0)) + (-3.0/4.0)) + theta*(3*t149 + t23*(t29 + (-9.0/4.0))))
        K_1_1 = -t15*t152*(kappa*(kappa*(-t32 + (-9.0/16.0)) + (-9.0/16.0)) + theta*(-t121 + t23*(-t33 + (-9.0/16.0))))
        K_1_2 = -t146*t153*(kappa*(kappa*(-t16 + (-9.0/32.0)) + (-15.0/32.0)) + theta*(-(1.0/8.0)*t149 + t23*(-t13 + (-9.0/32.0))))
        K_1_3 = -t147*t154*(kappa*(kappa*(-t36 + (-45.0/256.0)) + (-105.0/256.0)) + theta*(-(3.0/64.0)*t149 + t23*(-t37 + (-45.0/256.0))))
        K_2_0 = -t15*t150*(kappa*(kappa*(kappa*(kappa*((75.0/4.0) - t45) + (-15.0/2.0)) + (-15.0/8.0)) + (-15.0/16.0)) + theta*(t23*(kappa*(kappa*((225.0/4.0) - t46) - 15) + (-15.0/8.0)) + theta*(t43*(kappa*((225.0/4.0) - t47) + (-15.0/2.0)) + theta*(-(15.0/2.0)*t124 + t41*((75.0/4.0) - t46)))))
        K_2_1 = -t153*t3*(kappa*(kappa*(kappa*(kappa*(t48 + (-75.0/16.0)) + (-15.0/8.0)) + (-45.0/32.0)) + (-75.0/64.0)) + theta*(t23*(kappa*(kappa*(t49 + (-225.0/16.0)) + (-15.0/4.0)) + (-45.0/32.0)) + theta*(t43*(kappa*(t50 + (-225.0/16.0)) + (-15.0/8.0)) + theta*(((45.0/8.0))*t124 + t41*(t49 + (-75.0/16.0))))))
        K_2_2 = -t146*t154*(kappa*(kappa*(kappa*(kappa*(-t51 + (-25.0/32.0)) + (-15.0/16.0)) + (-75.0/64.0)) + (-175.0/128.0)) + theta*(t23*(kappa*(kappa*(-t52 + (-75.0/32.0)) + (-15.0/8.0)) + (-75.0/64.0)) + theta*(t43*(kappa*(-t48 + (-75.0/32.0)) + (-15.0/16.0)) + theta*(-t127 + t41*(-t52 + (-25.0/32.0))))))
        K_2_3 = -t147*t155*(kappa*(kappa*(kappa*(kappa*(-t53 + (-75.0/256.0)) + (-75.0/128.0)) + (-525.0/512.0)) + (-1575.0/1024.0)) + theta*(t23*(kappa*(kappa*(-t54 + (-225.0/256.0)) + (-75.0/64.0)) + (-525.0/512.0)) + theta*(t43*(kappa*(-t55 + (-225.0/256.0)) + (-75.0/128.0)) + theta*(-(15.0/128.0)*t124 + t41*(-t54 + (-75.0/256.0))))))
        K_3_0 = -t150*t18*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t63 + (-245.0/4.0)) + (315.0/4.0)) + (-175.0/8.0)) + (-35.0/8.0)) + (-63.0/32.0)) + (-35.0/32.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(t64 + (-1225.0/4.0)) + 315) + (-525.0/8.0)) + (-35.0/4.0)) + (-63.0/32.0)) + theta*(t43*(kappa*(kappa*(kappa*(t65 + (-1225.0/2.0)) + (945.0/2.0)) + (-525.0/8.0)) + (-35.0/8.0)) + theta*(t41*(kappa*(kappa*(t66 + (-1225.0/2.0)) + 315) + (-175.0/8.0)) + theta*(t62*(kappa*(t65 + (-1225.0/4.0)) + (315.0/4.0)) + theta*(14*t131 + t60*(t64 + (-245.0/4.0))))))))
        K_3_1 = -t152*t38*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((735.0/16.0) - t68) + (-315.0/16.0)) + (-175.0/32.0)) + (-105.0/32.0)) + (-315.0/128.0)) + (-245.0/128.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*((3675.0/16.0) - t69) + (-315.0/4.0)) + (-525.0/32.0)) + (-105.0/16.0)) + (-315.0/128.0)) + theta*(t43*(kappa*(kappa*(kappa*((3675.0/8.0) - t70) + (-945.0/8.0)) + (-525.0/32.0)) + (-105.0/32.0)) + theta*(t41*(kappa*(kappa*((3675.0/8.0) - t71) + (-315.0/4.0)) + (-175.0/32.0)) + theta*(t62*(kappa*((3675.0/16.0) - t70) + (-315.0/16.0)) + theta*(-(35.0/2.0)*t131 + t60*((735.0/16.0) - t69)))))))
        K_3_2 = -t146*t155*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t72 + (-245.0/32.0)) + (-105.0/32.0)) + (-175.0/64.0)) + (-175.0/64.0)) + (-735.0/256.0)) + (-735.0/256.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(t73 + (-1225.0/32.0)) + (-105.0/8.0)) + (-525.0/64.0)) + (-175.0/32.0)) + (-735.0/256.0)) + theta*(t43*(kappa*(kappa*(kappa*(t74 + (-1225.0/16.0)) + (-315.0/16.0)) + (-525.0/64.0)) + (-175.0/64.0)) + theta*(t41*(kappa*(kappa*(t75 + (-1225.0/16.0)) + (-105.0/8.0)) + (-175.0/64.0)) + theta*(t62*(kappa*(t74 + (-1225.0/32.0)) + (-105.0/32.0)) + theta*(((35.0/4.0))*t131 + t60*(t73 + (-245.0/32.0))))))))
        K_3_3 = -t147*t156*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(-t76 + (-245.0/256.0)) + (-315.0/256.0)) + (-875.0/512.0)) + (-1225.0/512.0)) + (-6615.0/2048.0)) + (-8085.0/2048.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(-t77 + (-1225.0/256.0)) + (-315.0/64.0)) + (-2625.0/512.0)) + (-1225.0/256.0)) + (-6615.0/2048.0)) + theta*(t43*(kappa*(kappa*(kappa*(-t78 + (-1225.0/128.0)) + (-945.0/128.0)) + (-2625.0/512.0)) + (-1225.0/512.0)) + theta*(t41*(kappa*(kappa*(-t79 + (-1225.0/128.0)) + (-315.0/64.0)) + (-875.0/512.0)) + theta*(t62*(kappa*(-t78 + (-1225.0/256.0)) + (-315.0/256.0)) + theta*(-t133 + t60*(-t77 + (-245.0/256.0))))))))
        K_4_0 = -t150*t38*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((567.0/4.0) - t49) - 315) + (2205.0/8.0)) + (-945.0/16.0)) + (-315.0/32.0)) + (-63.0/16.0)) + (-135.0/64.0)) + (-315.0/256.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((3969.0/4.0) - t87) - 1890) + (11025.0/8.0)) + (-945.0/4.0)) + (-945.0/32.0)) + (-63.0/8.0)) + (-135.0/64.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*((11907.0/4.0) - t88) - 4725) + (11025.0/4.0)) + (-2835.0/8.0)) + (-945.0/32.0)) + (-63.0/16.0)) + theta*(t41*(kappa*(kappa*(kappa*(kappa*((19845.0/4.0) - t89) - 6300) + (11025.0/4.0)) + (-945.0/4.0)) + (-315.0/32.0)) + theta*(t62*(kappa*(kappa*(kappa*((19845.0/4.0) - t90) - 4725) + (11025.0/8.0)) + (-945.0/16.0)) + theta*(t60*(kappa*(kappa*((11907.0/4.0) - t89) - 1890) + (2205.0/8.0)) + theta*(t86*(kappa*((3969.0/4.0) - t88) - 315) + theta*(-(45.0/2.0)*t137 + t85*((567.0/4.0) - t87)))))))))
        K_4_1 = -t152*t56*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t91 + (-2835.0/16.0)) + (945.0/4.0)) + (-2205.0/32.0)) + (-945.0/64.0)) + (-945.0/128.0)) + (-315.0/64.0)) + (-945.0/256.0)) + (-2835.0/1024.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t92 + (-19845.0/16.0)) + (2835.0/2.0)) + (-11025.0/32.0)) + (-945.0/16.0)) + (-2835.0/128.0)) + (-315.0/32.0)) + (-945.0/256.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*(t93 + (-59535.0/16.0)) + (14175.0/4.0)) + (-11025.0/16.0)) + (-2835.0/32.0)) + (-2835.0/128.0)) + (-315.0/64.0)) + theta*(t41*(kappa*(kappa*(kappa*(kappa*(t94 + (-99225.0/16.0)) + 4725) + (-11025.0/16.0)) + (-945.0/16.0)) + (-945.0/128.0)) + theta*(t62*(kappa*(kappa*(kappa*(t95 + (-99225.0/16.0)) + (14175.0/4.0)) + (-11025.0/32.0)) + (-945.0/64.0)) + theta*(t60*(kappa*(kappa*(t94 + (-59535.0/16.0)) + (2835.0/2.0)) + (-2205.0/32.0)) + theta*(t86*(kappa*(t93 + (-19845.0/16.0)) + (945.0/4.0)) + theta*(((315.0/8.0))*t137 + t85*(t92 + (-2835.0/16.0))))))))))
        K_4_2 = -t146*t156*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2835.0/32.0) - t97) + (-315.0/8.0)) + (-735.0/64.0)) + (-945.0/128.0)) + (-1575.0/256.0)) + (-735.0/128.0)) + (-2835.0/512.0)) + (-10395.0/2048.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((19845.0/32.0) - t70) + (-945.0/4.0)) + (-3675.0/64.0)) + (-945.0/32.0)) + (-4725.0/256.0)) + (-735.0/64.0)) + (-2835.0/512.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*((59535.0/32.0) - t98) + (-4725.0/8.0)) + (-3675.0/32.0)) + (-2835.0/64.0)) + (-4725.0/256.0)) + (-735.0/128.0)) + theta*(t41*(kappa*(kappa*(kappa*(kappa*((99225.0/32.0) - t99) + (-1575.0/2.0)) + (-3675.0/32.0)) + (-945.0/32.0)) + (-1575.0/256.0)) + theta*(t62*(kappa*(kappa*(kappa*((99225.0/32.0) - t100) + (-4725.0/8.0)) + (-3675.0/64.0)) + (-945.0/128.0)) + theta*(t60*(kappa*(kappa*((59535.0/32.0) - t99) + (-945.0/4.0)) + (-735.0/64.0)) + theta*(t86*(kappa*((19845.0/32.0) - t98) + (-315.0/8.0)) + theta*(-(525.0/16.0)*t137 + t85*((2835.0/32.0) - t70)))))))))
        K_4_3 = -t101*t147*t151*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t102 + (-2835.0/256.0)) + (-315.0/64.0)) + (-2205.0/512.0)) + (-4725.0/1024.0)) + (-11025.0/2048.0)) + (-6615.0/1024.0)) + (-31185.0/4096.0)) + (-135135.0/16384.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t103 + (-19845.0/256.0)) + (-945.0/32.0)) + (-11025.0/512.0)) + (-4725.0/256.0)) + (-33075.0/2048.0)) + (-6615.0/512.0)) + (-31185.0/4096.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*(t104 + (-59535.0/256.0)) + (-4725.0/64.0)) + (-11025.0/256.0)) + (-14175.0/512.0)) + (-33075.0/2048.0)) + (-6615.0/1024.0)) + theta*(t41*(kappa*(kappa*(kappa*(kappa*(t105 + (-99225.0/256.0)) + (-1575.0/16.0)) + (-11025.0/256.0)) + (-4725.0/256.0)) + (-11025.0/2048.0)) + theta*(t62*(kappa*(kappa*(kappa*(t106 + (-99225.0/256.0)) + (-4725.0/64.0)) + (-11025.0/512.0)) + (-4725.0/1024.0)) + theta*(t60*(kappa*(kappa*(t105 + (-59535.0/256.0)) + (-945.0/32.0)) + (-2205.0/512.0)) + theta*(t86*(kappa*(t104 + (-19845.0/256.0)) + (-315.0/64.0)) + theta*(((1575.0/128.0))*t137 + t85*(t103 + (-2835.0/256.0))))))))))
        G_0_0 = -t161*(t159*(t158*((63.0/2.0) - t157) + (-161.0/4.0)) + t159*(t158*(t157 + (3.0/2.0)) + (-3.0/4.0)))
        G_0_1 = -t161*(t163*(t158*(-t162 + (-21.0/8.0)) + (-9.0/16.0)) + t163*(t158*(t162 + (-81.0/8.0)) + (277.0/16.0)))
        G_0_2 = -t161*(t165*(t158*(-t164 + (-13.0/16.0)) + (-15.0/32.0)) + t165*(t158*(t164 + (-33.0/16.0)) + (139.0/32.0)))
        G_0_3 = -t161*(t167*(t158*(-t166 + (-57.0/128.0)) + (-105.0/256.0)) + t167*(t158*(t166 + (-117.0/128.0)) + (581.0/256.0)))
        G_1_0 = -t161*(t163*(t158*(t158*(t158*(90 - t168) - 30) + (-15.0/4.0)) + (-15.0/16.0)) + t163*(t158*(t158*(t158*(t168 - 430) + 774) + (-2363.0/4.0)) + (3127.0/16.0))) - t44
        G_1_1 = -t161*(t165*(t158*(t158*(t158*((795.0/2.0) - t169) + (-1797.0/2.0)) + (15447.0/16.0)) + (-35229.0/64.0)) + t165*(t158*(t158*(t158*(t169 + (15.0/2.0)) + (-15.0/2.0)) + (-45.0/16.0)) + (-75.0/64.0)))
        G_1_2 = -t161*(t167*(t158*(t158*(t158*(-t170 + (-55.0/4.0)) + (-15.0/4.0)) + (-75.0/32.0)) + (-175.0/128.0)) + t167*(t158*(t158*(t158*(t170 + (-315.0/4.0)) + (851.0/4.0)) + (-9303.0/32.0)) + (29367.0/128.0)))
        G_1_3 = -t161*(t172*(t158*(t158*(t158*(-t171 + (-105.0/32.0)) + (-75.0/32.0)) + (-525.0/256.0)) + (-1575.0/1024.0)) + t172*(t158*(t158*(t158*(t171 + (-365.0/32.0)) + (1143.0/32.0)) + (-15065.0/256.0)) + (59903.0/1024.0)))
        G_2_0 = -t161*(t165*(t158*(t158*(t158*(t158*(t158*(4088 - t173) - 9372) + 10033) + (-11397.0/2.0)) + (23997.0/16.0)) + (-3193.0/32.0)) + t165*(t158*(t158*(t158*(t158*(t158*(t173 - 1512) + 1260) - 175) + (-35.0/2.0)) + (-63.0/16.0)) + (-35.0/32.0)))
        G_2_1 = -t161*(t167*(t158*(t158*(t158*(t158*(t158*(910 - t174) - 315) + (-175.0/4.0)) + (-105.0/8.0)) + (-315.0/64.0)) + (-245.0/128.0)) + t167*(t158*(t158*(t158*(t158*(t158*(t174 - 6090) + 16815) + (-93455.0/4.0)) + (151937.0/8.0)) + (-566823.0/64.0)) + (259001.0/128.0))) - t67
        G_2_2 = -t161*(t172*(t158*(t158*(t158*(t158*(t158*(3535 - t175) + (-22755.0/2.0)) + (154545.0/8.0)) + (-323961.0/16.0)) + (1705293.0/128.0)) + (-1330909.0/256.0)) + t172*(t158*(t158*(t158*(t158*(t158*(t175 + 35) + (-105.0/2.0)) + (-175.0/8.0)) + (-175.0/16.0)) + (-735.0/128.0)) + (-735.0/256.0)))
        G_2_3 = -t161*(t177*(t158*(t158*(t158*(t158*(t158*(-t176 + (-525.0/8.0)) + (-315.0/16.0)) + (-875.0/64.0)) + (-1225.0/128.0)) + (-6615.0/1024.0)) + (-8085.0/2048.0)) + t177*(t158*(t158*(t158*(t158*(t158*(t176 + (-4025.0/8.0)) + (29535.0/16.0)) + (-236235.0/64.0)) + (602817.0/128.0)) + (-4050819.0/1024.0)) + (4377865.0/2048.0)))
        G_3_0 = -t161*(t167*(t158*(t158*(t158*(t158*(t158*(t158*(t158*(15264 - t178) - 20160) + 8820) - 945) + (-315.0/4.0)) + (-63.0/4.0)) + (-135.0/32.0)) + (-315.0/256.0)) + t167*(t158*(t158*(t158*(t158*(t158*(t158*(t158*(t178 - 31968) + 89024) - 123740) + 99753) + (-181435.0/4.0)) + (40171.0/4.0)) + (-19299.0/32.0)) + (-7285.0/256.0)))
        G_3_1 = -t161*(t172*(t158*(t158*(t158*(t158*(t158*(t158*(t158*(65016 - t179) - 211792) + 362383) + (-1524135.0/4.0)) + (3985103.0/16.0)) + (-1540769.0/16.0)) + (2394195.0/128.0)) + (-1007485.0/1024.0)) + t172*(t158*(t158*(t158*(t158*(t158*(t158*(t158*(t179 - 17640) + 15120) - 2205) + (-945.0/4.0)) + (-945.0/16.0)) + (-315.0/16.0)) + (-945.0/128.0)) + (-2835.0/1024.0)))
        G_3_2 = -t161*(t177*(t158*(t158*(t158*(t158*(t158*(t158*(t158*(7140 - t180) - 2520) + (-735.0/2.0)) + (-945.0/8.0)) + (-1575.0/32.0)) + (-735.0/32.0)) + (-2835.0/256.0)) + (-10395.0/2048.0)) + t177*(t158*(t158*(t158*(t158*(t158*(t158*(t158*(t180 - 61740) + 229880) + (-931315.0/2.0)) + (4809545.0/8.0)) + (-16315815.0/32.0)) + (8985211.0/32.0)) + (-24262159.0/256.0)) + (33910187.0/2048.0))) - t96
        G_3_3 = -t161*(t182*(t158*(t158*(t158*(t158*(t158*(t158*(t158*((51975.0/2.0) - t181) - 108745) + (4064095.0/16.0)) + (-24808995.0/64.0)) + (102991215.0/256.0)) + (-73147077.0/256.0)) + (278488803.0/2048.0)) + (-661676849.0/16384.0)) + t182*(t158*(t158*(t158*(t158*(t158*(t158*(t158*(t181 + (315.0/2.0)) - 315) + (-2205.0/16.0)) + (-4725.0/64.0)) + (-11025.0/256.0)) + (-6615.0/256.0)) + (-31185.0/2048.0)) + (-135135.0/16384.0)))
        gA_0 = t116*(2*math.pi*chi*t158*t184 - t158*t183*((3.0/8.0) - (9.0/8.0)*alpha)) + (15.0/4.0)
        gA_1 = t116*(t185*t187 - t187*(t158*(t158*(((15.0/8.0))*alpha + (15.0/8.0)) + (-15.0/2.0)) + (15.0/4.0)))
        gA_2 = t116*(2*math.pi*chi*t189*t190 - t183*t189*(t158*(t186*((175.0/8.0) - t188) + (-175.0/8.0)) + (35.0/4.0)))
        gA_3 = t116*(t192*t193 - t192*(t158*(t186*(t158*(((945.0/32.0))*alpha + (-4725.0/32.0)) + (315.0/2.0)) + (-945.0/16.0)) + (315.0/16.0)))
        gB_0 = t158*t184*t194
        gB_1 = t185*t186*t194
        gB_2 = t189*t190*t194
        gB_3 = t191*t193*t194
        gp0 = 1.0/G_0_0
        gf1_0 = G_1_0*gp0
        ga1_1_0 = G_1_1 - gf1_0*G_0_1
        ga1_2_0 = G_1_2 - gf1_0*G_0_2
        ga1_3_0 = G_1_3 - gf1_0*G_0_3
        gb0_1_0 = gA_1 - gf1_0*gA_0
        gb1_1_0 = gB_1 - gf1_0*gB_0
        gf2_0 = G_2_0*gp0
        ga2_1_0 = G_2_1 - gf2_0*G_0_1
        ga2_2_0 = G_2_2 - gf2_0*G_0_2
        ga2_3_0 = G_2_3 - gf2_0*G_0_3
        gb0_2_0 = gA_2 - gf2_0*gA_0
        gb1_2_0 = gB_2 - gf2_0*gB_0
        gf3_0 = G_3_0*gp0
        ga3_1_0 = G_3_1 - gf3_0*G_0_1
        ga3_2_0 = G_3_2 - gf3_0*G_0_2
        ga3_3_0 = G_3_3 - gf3_0*G_0_3
        gb0_3_0 = gA_3 - gf3_0*gA_0
        gb1_3_0 = gB_3 - gf3_0*gB_0
        gp1 = 1.0/ga1_1_0
        gf2_1 = ga2_1_0*gp1
        ga2_2_1 = ga2_2_0 - gf2_1*ga1_2_0
        ga2_3_1 = ga2_3_0 - gf2_1*ga1_3_0
        gb0_2_1 = gb0_2_0 - gf2_1*gb0_1_0
        gb1_2_1 = gb1_2_0 - gf2_1*gb1_1_0
        gf3_1 = ga3_1_0*gp1
        ga3_2_1 = ga3_2_0 - gf3_1*ga1_2_0
        ga3_3_1 = ga3_3_0 - gf3_1*ga1_3_0
        gb0_3_1 = gb0_3_0 - gf3_1*gb0_1_0
        gb1_3_1 = gb1_3_0 - gf3_1*gb1_1_0
        gp2 = 1.0/ga2_2_1
        gf3_2 = ga3_2_1*gp2
        ga3_3_2 = ga3_3_1 - gf3_2*ga2_3_1
        gb0_3_2 = gb0_3_1 - gf3_2*gb0_2_1
        gb1_3_2 = gb1_3_1 - gf3_2*gb1_2_1
        gp3 = 1.0/ga3_3_2
        gx0_3 = gb0_3_2*gp3
        gx1_3 = gb1_3_2*gp3
        gx0_2 = (gb0_2_1 - ga2_3_1*gx0_3)*gp2
        gx1_2 = (gb1_2_1 - ga2_3_1*gx1_3)*gp2
        gx0_1 = (gb0_1_0 - ga1_2_0*gx0_2 - ga1_3_0*gx0_3)*gp1
        gx1_1 = (gb1_1_0 - ga1_2_0*gx1_2 - ga1_3_0*gx1_3)*gp1
        gx0_0 = (gA_0 - G_0_1*gx0_1 - G_0_2*gx0_2 - G_0_3*gx0_3)*gp0
        gx1_0 = (gB_0 - G_0_1*gx1_1 - G_0_2*gx1_2 - G_0_3*gx1_3)*gp0
        rA_0 = sA_0 - K_0_0*gx0_0 - K_0_1*gx0_1 - K_0_2*gx0_2 - K_0_3*gx0_3
        rA_1 = sA_1 - K_1_0*gx0_0 - K_1_1*gx0_1 - K_1_2*gx0_2 - K_1_3*gx0_3
        rA_2 = sA_2 - K_2_0*gx0_0 - K_2_1*gx0_1 - K_2_2*gx0_2 - K_2_3*gx0_3
        rA_3 = sA_3 - K_3_0*gx0_0 - K_3_1*gx0_1 - K_3_2*gx0_2 - K_3_3*gx0_3
        rA_4 = sA_4 - K_4_0*gx0_0 - K_4_1*gx0_1 - K_4_2*gx0_2 - K_4_3*gx0_3
        rC_0 = sC_0 - K_0_0*gx1_0 - K_0_1*gx1_1 - K_0_2*gx1_2 - K_0_3*gx1_3
        rC_1 = sC_1 - K_1_0*gx1_0 - K_1_1*gx1_1 - K_1_2*gx1_2 - K_1_3*gx1_3
        rC_2 = sC_2 - K_2_0*gx1_0 - K_2_1*gx1_1 - K_2_2*gx1_2 - K_2_3*gx1_3
        rC_3 = sC_3 - K_3_0*gx1_0 - K_3_1*gx1_1 - K_3_2*gx1_2 - K_3_3*gx1_3
        rC_4 = sC_4 - K_4_0*gx1_0 - K_4_1*gx1_1 - K_4_2*gx1_2 - K_4_3*gx1_3
        ap0 = 1.0/A_0_0
        af1_0 = A_1_0*ap0
        aa1_1_0 = A_1_1 - af1_0*A_0_1
        aa1_2_0 = A_1_2 - af1_0*A_0_2
        aa1_3_0 = A_1_3 - af1_0*A_0_3
        aa1_4_0 = A_1_4 - af1_0*A_0_4
        ab0_1_0 = sB_1 - af1_0*sB_0
        ab1_1_0 = rA_1 - af1_0*rA_0
        ab2_1_0 = rC_1 - af1_0*rC_0
        af2_0 = A_2_0*ap0
        aa2_1_0 = A_2_1 - af2_0*A_0_1
        aa2_2_0 = A_2_2 - af2_0*A_0_2
        aa2_3_0 = A_2_3 - af2_0*A_0_3
        aa2_4_0 = A_2_4 - af2_0*A_0_4
        ab0_2_0 = sB_2 - af2_0*sB_0
        ab1_2_0 = rA_2 - af2_0*rA_0
        ab2_2_0 = rC_2 - af2_0*rC_0
        af3_0 = A_3_0*ap0
        aa3_1_0 = A_3_1 - af3_0*A_0_1
        aa3_2_0 = A_3_2 - af3_0*A_0_2
        aa3_3_0 = A_3_3 - af3_0*A_0_3
        aa3_4_0 = A_3_4 - af3_0*A_0_4
        ab0_3_0 = sB_3 - af3_0*sB_0
        ab1_3_0 = rA_3 - af3_0*rA_0
        ab2_3_0 = rC_3 - af3_0*rC_0
        af4_0 = A_4_0*ap0
        aa4_1_0 = A_4_1 - af4_0*A_0_1
        aa4_2_0 = A_4_2 - af4_0*A_0_2
        aa4_3_0 = A_4_3 - af4_0*A_0_3
        aa4_4_0 = A_4_4 - af4_0*A_0_4
        ab0_4_0 = sB_4 - af4_0*sB_0
        ab1_4_0 = rA_4 - af4_0*rA_0
        ab2_4_0 = rC_4 - af4_0*rC_0
        ap1 = 1.0/aa1_1_0
        af2_1 = aa2_1_0*ap1
        aa2_2_1 = aa2_2_0 - af2_1*aa1_2_0
        aa2_3_1 = aa2_3_0 - af2_1*aa1_3_0
        aa2_4_1 = aa2_4_0 - af2_1*aa1_4_0
        ab0_2_1 = ab0_2_0 - af2_1*ab0_1_0
        ab1_2_1 = ab1_2_0 - af2_1*ab1_1_0
        ab2_2_1 = ab2_2_0 - af2_1*ab2_1_0
        af3_1 = aa3_1_0*ap1
        aa3_2_1 = aa3_2_0 - af3_1*aa1_2_0
        aa3_3_1 = aa3_3_0 - af3_1*aa1_3_0
        aa3_4_1 = aa3_4_0 - af3_1*aa1_4_0
        ab0_3_1 = ab0_3_0 - af3_1*ab0_1_0
        ab1_3_1 = ab1_3_0 - af3_1*ab1_1_0
        ab2_3_1 = ab2_3_0 - af3_1*ab2_1_0
        af4_1 = aa4_1_0*ap1
        aa4_2_1 = aa4_2_0 - af4_1*aa1_2_0
        aa4_3_1 = aa4_3_0 - af4_1*aa1_3_0
        aa4_4_1 = aa4_4_0 - af4_1*aa1_4_0
        ab0_4_1 = ab0_4_0 - af4_1*ab0_1_0
        ab1_4_1 = ab1_4_0 - af4_1*ab1_1_0
        ab2_4_1 = ab2_4_0 - af4_1*ab2_1_0
        ap2 = 1.0/aa2_2_1
        af3_2 = aa3_2_1*ap2
        aa3_3_2 = aa3_3_1 - af3_2*aa2_3_1
        aa3_4_2 = aa3_4_1 - af3_2*aa2_4_1
        ab0_3_2 = ab0_3_1 - af3_2*ab0_2_1
        ab1_3_2 = ab1_3_1 - af3_2*ab1_2_1
        ab2_3_2 = ab2_3_1 - af3_2*ab2_2_1
        af4_2 = aa4_2_1*ap2
        aa4_3_2 = aa4_3_1 - af4_2*aa2_3_1
        aa4_4_2 = aa4_4_1 - af4_2*aa2_4_1
        ab0_4_2 = ab0_4_1 - af4_2*ab0_2_1
        ab1_4_2 = ab1_4_1 - af4_2*ab1_2_1
        ab2_4_2 = ab2_4_1 - af4_2*ab2_2_1
        ap3 = 1.0/aa3_3_2
        af4_3 = aa4_3_2*ap3
        aa4_4_3 = aa4_4_2 - af4_3*aa3_4_2
        ab0_4_3 = ab0_4_2 - af4_3*ab0_3_2
        ab1_4_3 = ab1_4_2 - af4_3*ab1_3_2
        ab2_4_3 = ab2_4_2 - af4_3*ab2_3_2
        ap4 = 1.0/aa4_4_3
        ax0_4 = ab0_4_3*ap4
        ax1_4 = ab1_4_3*ap4
        ax2_4 = ab2_4_3*ap4
        ax0_3 = (ab0_3_2 - aa3_4_2*ax0_4)*ap3
        ax1_3 = (ab1_3_2 - aa3_4_2*ax1_4)*ap3
        ax2_3 = (ab2_3_2 - aa3_4_2*ax2_4)*ap3
        ax0_2 = (ab0_2_1 - aa2_3_1*ax0_3 - aa2_4_1*ax0_4)*ap2
        ax1_2 = (ab1_2_1 - aa2_3_1*ax1_3 - aa2_4_1*ax1_4)*ap2
        ax2_2 = (ab2_2_1 - aa2_3_1*ax2_3 - aa2_4_1*ax2_4)*ap2
        ax0_1 = (ab0_1_0 - aa1_2_0*ax0_2 - aa1_3_0*ax0_3 - aa1_4_0*ax0_4)*ap1
        ax1_1 = (ab1_1_0 - aa1_2_0*ax1_2 - aa1_3_0*ax1_3 - aa1_4_0*ax1_4)*ap1
        ax2_1 = (ab2_1_0 - aa1_2_0*ax2_2 - aa1_3_0*ax2_3 - aa1_4_0*ax2_4)*ap1
        ax0_0 = (sB_0 - A_0_1*ax0_1 - A_0_2*ax0_2 - A_0_3*ax0_3 - A_0_4*ax0_4)*ap0
        ax1_0 = (rA_0 - A_0_1*ax1_1 - A_0_2*ax1_2 - A_0_3*ax1_3 - A_0_4*ax1_4)*ap0
        ax2_0 = (rC_0 - A_0_1*ax2_1 - A_0_2*ax2_2 - A_0_3*ax2_3 - A_0_4*ax2_4)*ap0
        D0_star = -gamma*ax0_0
        DT_star = -gamma*ax1_0
        D_star = -gamma*ax2_0
        out[0, i] = D0_star
        out[1, i] = DT_star
        out[2, i] = D_star


@njit(cache=True)
def transport_sonine5(M, omega, phi, alpha, alpha0, gamma, dgamma, chi, dchi, chi0, dchi0, dmu0):
    """(D0*, D^T*, D*) in Sonine order 5 at one point (transport_block5)."""
    x = np.empty((12, 1))
    r = np.empty((3, 1))
    x[0, 0] = M
    x[1, 0] = omega
    x[2, 0] = phi
    x[3, 0] = alpha
    x[4, 0] = alpha0
    x[5, 0] = gamma
    x[6, 0] = dgamma
    x[7, 0] = chi
    x[8, 0] = dchi
    x[9, 0] = chi0
    x[10, 0] = dchi0
    x[11, 0] = dmu0
    _ = transport_block5(x, r, 1)
    return (r[0, 0], r[1, 0], r[2, 0])


@njit(cache=True, error_model="numpy", fastmath={"contract"})
def transport_block6(x, out, n):
    """(D0*, D^T*, D*) in Sonine order 6 at points i < n: Galerkin solve behind (a1)-(a3), x: rows M, omega, phi, alpha, alpha0, gamma, dgamma, chi, dchi, chi0, dchi0, dmu0."""
    for i in range(n):
        M = x[0, i]
        omega = x[1, i]
        phi = x[2, i]
        alpha = x[3, i]
        alpha0 = x[4, i]
        gamma = x[5, i]
        dgamma = x[6, i]
        chi = x[7, i]
        dchi = x[8, i]
        chi0 = x[9, i]
        dchi0 = x[10, i]
        dmu0 = x[11, i]
        theta = M/gamma
        kappa = (1.0 + alpha0)/(1.0 + M)
        t0 = theta + 1
        t1 = math.sqrt(t0)
        t2 = 2*kappa
        t3 = math.sqrt(theta)**3
        t4 = math.sqrt(math.pi)
        t5 = ((1.0/2.0))*omega + (1.0/2.0)
        t6 = t4*t5**2
        t7 = t6/t3
        t8 = chi0*t7
        t9 = 1/t1
        t10 = chi0*kappa
        t11 = t10*t9
        t12 = (1.0/math.sqrt(t0)**3)
        t13 = ((1.0/4.0))*kappa
        t14 = t12*t13
        t15 = (1.0/math.sqrt(t0)**5)
        t16 = ((1.0/8.0))*kappa
        t17 = t15*t16
        t18 = t10*t7
        t19 = (1.0/math.sqrt(t0)**7)
        t20 = ((5.0/64.0))*t19
        t21 = (1.0/math.sqrt(t0)**9)
        t22 = ((7.0/128.0))*t21
        t23 = math.sqrt(2)*t4
        t24 = chi*t23*(alpha - 1)*(alpha + 1)
        t25 = kappa**2
        t26 = t25*theta
        t27 = 4*kappa
        t28 = 2*chi0
        t29 = t28*t7
        t30 = 3*kappa
        t31 = 6*kappa
        t32 = kappa*theta
        t33 = t12*t29
        t34 = ((3.0/4.0))*kappa
        t35 = ((3.0/2.0))*kappa
        t36 = t15*t29
        t37 = t19*t29
        t38 = ((3.0/64.0))*kappa
        t39 = ((3.0/32.0))*kappa
        t40 = t21*t29
        t41 = ((3.0/128.0))*kappa
        t42 = (1.0/math.sqrt(t0)**11)
        t43 = t29*t42
        t44 = 12*kappa
        t45 = kappa**4
        t46 = t45*theta
        t47 = kappa**3
        t48 = ((35.0/4.0))*t24
        t49 = ((15.0/2.0))*kappa
        t50 = 30*kappa
        t51 = 45*kappa
        t52 = ((45.0/8.0))*kappa
        t53 = ((45.0/2.0))*kappa
        t54 = ((135.0/4.0))*kappa
        t55 = ((15.0/16.0))*kappa
        t56 = ((15.0/4.0))*kappa
        t57 = ((15.0/128.0))*kappa
        t58 = ((15.0/32.0))*kappa
        t59 = ((45.0/64.0))*kappa
        t60 = ((9.0/256.0))*kappa
        t61 = ((9.0/64.0))*kappa
        t62 = ((27.0/128.0))*kappa
        t63 = (1.0/math.sqrt(t0)**13)
        t64 = t29*t63
        t65 = 24*kappa
        t66 = 60*kappa
        t67 = kappa**6
        t68 = t67*theta
        t69 = kappa**5
        t70 = 14*kappa
        t71 = 84*kappa
        t72 = 210*kappa
        t73 = 280*kappa
        t74 = ((315.0/16.0))*t24
        t75 = ((35.0/2.0))*kappa
        t76 = 105*kappa
        t77 = ((525.0/2.0))*kappa
        t78 = 350*kappa
        t79 = ((35.0/4.0))*kappa
        t80 = ((105.0/2.0))*kappa
        t81 = ((525.0/4.0))*kappa
        t82 = 175*kappa
        t83 = ((35.0/32.0))*kappa
        t84 = ((105.0/16.0))*kappa
        t85 = ((525.0/32.0))*kappa
        t86 = ((175.0/8.0))*kappa
        t87 = ((7.0/64.0))*kappa
        t88 = ((21.0/32.0))*kappa
        t89 = ((105.0/64.0))*kappa
        t90 = ((35.0/16.0))*kappa
        t91 = (1.0/math.sqrt(t0)**15)
        t92 = t29*t91
        t93 = 5*kappa
        t94 = 40*kappa
        t95 = 140*kappa
        t96 = kappa**8
        t97 = t96*theta
        t98 = kappa**7
        t99 = 180*kappa
        t100 = 630*kappa
        t101 = 1260*kappa
        t102 = 1575*kappa
        t103 = ((315.0/8.0))*kappa
        t104 = 315*kappa
        t105 = ((2205.0/2.0))*kappa
        t106 = 2205*kappa
        t107 = ((11025.0/4.0))*kappa
        t108 = ((1155.0/32.0))*t24
        t109 = ((525.0/16.0))*kappa
        t110 = ((3675.0/4.0))*kappa
        t111 = ((3675.0/2.0))*kappa
        t112 = ((18375.0/8.0))*kappa
        t113 = ((1575.0/128.0))*kappa
        t114 = ((1575.0/16.0))*kappa
        t115 = ((11025.0/32.0))*kappa
        t116 = ((11025.0/16.0))*kappa
        t117 = ((55125.0/64.0))*kappa
        t118 = ((315.0/256.0))*kappa
        t119 = ((315.0/32.0))*kappa
        t120 = ((2205.0/64.0))*kappa
        t121 = ((2205.0/32.0))*kappa
        t122 = ((11025.0/128.0))*kappa
        t123 = (1.0/math.sqrt(t0)**17)
        t124 = t123*t29
        t125 = 270*kappa
        t126 = 720*kappa
        t127 = kappa**10
        t128 = kappa**9
        t129 = 33*kappa
        t130 = 330*kappa
        t131 = 1485*kappa
        t132 = 3960*kappa
        t133 = 6930*kappa
        t134 = 8316*kappa
        t135 = ((297.0/4.0))*kappa
        t136 = ((1485.0/2.0))*kappa
        t137 = ((13365.0/4.0))*kappa
        t138 = 8910*kappa
        t139 = ((31185.0/2.0))*kappa
        t140 = 18711*kappa
        t141 = ((693.0/8.0))*kappa
        t142 = ((3465.0/4.0))*kappa
        t143 = ((31185.0/8.0))*kappa
        t144 = 10395*kappa
        t145 = ((72765.0/4.0))*kappa
        t146 = ((43659.0/2.0))*kappa
        t147 = ((15015.0/256.0))*t24
        t148 = ((3465.0/64.0))*kappa
        t149 = ((17325.0/32.0))*kappa
        t150 = ((155925.0/64.0))*kappa
        t151 = ((51975.0/8.0))*kappa
        t152 = ((363825.0/32.0))*kappa
        t153 = ((218295.0/16.0))*kappa
        t154 = (1.0/math.sqrt(t0)**19)
        t155 = ((2079.0/128.0))*kappa
        t156 = ((10395.0/64.0))*kappa
        t157 = ((93555.0/128.0))*kappa
        t158 = ((31185.0/16.0))*kappa
        t159 = ((218295.0/64.0))*kappa
        t160 = ((130977.0/32.0))*kappa
        t161 = 1/theta
        t162 = ((3.0/2.0))*t161
        t163 = 2*theta
        t164 = chi*phi
        t165 = t163*t164
        t166 = math.pi*t161*t5**3
        t167 = ((1.0/2.0))*kappa
        t168 = -t167*theta - t167
        t169 = t166*t28
        t170 = 6*phi/math.pi
        t171 = ((15.0/4.0))*t161
        t172 = theta**2
        t173 = ((3.0/4.0))*t47
        t174 = kappa*(t34 + (-9.0/4.0)) + (3.0/2.0)
        t175 = t173*theta
        t176 = kappa*t174 + theta*(t175 + t25*(t35 + (-9.0/4.0)))
        t177 = t25*(kappa*(kappa*((75.0/16.0) - t55) + (-15.0/2.0)) + (15.0/4.0))
        t178 = t69*theta
        t179 = ((45.0/16.0))*kappa
        t180 = t179 + (-75.0/16.0)
        t181 = ((15.0/16.0))*t178
        t182 = t177 + theta*(t47*(kappa*((75.0/8.0) - t179) + (-15.0/2.0)) + theta*(-t180*t45 - t181))
        t183 = t47*(kappa*(kappa*(kappa*(t83 + (-245.0/32.0)) + (315.0/16.0)) + (-175.0/8.0)) + (35.0/4.0))
        t184 = t84 + (-735.0/32.0)
        t185 = t98*theta
        t186 = ((35.0/8.0))*kappa
        t187 = ((35.0/32.0))*t185
        t188 = t183 + theta*(t45*(kappa*(kappa*(t186 + (-735.0/32.0)) + (315.0/8.0)) + (-175.0/8.0)) + theta*(t69*(kappa*t184 + (315.0/16.0)) + theta*(t187 + t67*(t186 + (-245.0/32.0)))))
        t189 = t45*(kappa*(kappa*(kappa*(kappa*((2835.0/256.0) - t118) + (-315.0/8.0)) + (2205.0/32.0)) + (-945.0/16.0)) + (315.0/16.0))
        t190 = t113 + (-8505.0/128.0)
        t191 = t128*theta
        t192 = ((1575.0/256.0))*kappa
        t193 = ((315.0/256.0))*t191
        t194 = t189 + theta*(t69*(kappa*(kappa*(kappa*((2835.0/64.0) - t192) + (-945.0/8.0)) + (2205.0/16.0)) + (-945.0/16.0)) + theta*(t67*(kappa*(-kappa*t190 + (-945.0/8.0)) + (2205.0/32.0)) + theta*(t98*(kappa*((2835.0/64.0) - t113) + (-315.0/8.0)) + theta*(-t193 + t96*((2835.0/256.0) - t192)))))
        t195 = t69*(kappa*(kappa*(kappa*(kappa*(kappa*(((693.0/512.0))*kappa + (-7623.0/512.0)) + (17325.0/256.0)) + (-10395.0/64.0)) + (3465.0/16.0)) + (-4851.0/32.0)) + (693.0/16.0))
        t196 = ((10395.0/512.0))*kappa
        t197 = t196 + (-38115.0/256.0)
        t198 = kappa**11*theta
        t199 = ((2079.0/256.0))*kappa
        t200 = t195 + theta*(t67*(kappa*(kappa*(kappa*(kappa*(t199 + (-38115.0/512.0)) + (17325.0/64.0)) + (-31185.0/64.0)) + (3465.0/8.0)) + (-4851.0/32.0)) + theta*(t98*(kappa*(kappa*(kappa*t197 + (51975.0/128.0)) + (-31185.0/64.0)) + (3465.0/16.0)) + theta*(t96*(kappa*(kappa*(((3465.0/128.0))*kappa + (-38115.0/256.0)) + (17325.0/64.0)) + (-10395.0/64.0)) + theta*(t128*(kappa*(t196 + (-38115.0/512.0)) + (17325.0/256.0)) + theta*(t127*(t199 + (-7623.0/512.0)) + ((693.0/512.0))*t198)))))
        t201 = dmu0*t162
        t202 = 4*t164*theta
        t203 = dchi*phi**2*t163
        t204 = dgamma*phi/gamma
        t205 = t6*math.sqrt(theta)
        t206 = chi0*t6
        t207 = math.sqrt(theta)**5
        t208 = math.sqrt(theta)**7
        t209 = t10*t6
        t210 = math.sqrt(theta)**9
        t211 = t47*theta
        t212 = t205*t28
        t213 = t28*t6
        t214 = t213*t3
        t215 = t207*t213
        t216 = t208*t213
        t217 = t210*t213
        t218 = 6*alpha
        t219 = ((1.0/2.0))*alpha + (1.0/2.0)
        t220 = ((1.0/4.0))*t219
        t221 = 2*chi
        t222 = t221*t23
        t223 = ((3.0/2.0))*alpha
        t224 = ((1.0/8.0))*t219
        t225 = ((1.0/4.0))*alpha
        t226 = ((1.0/16.0))*t219
        t227 = ((3.0/32.0))*alpha
        t228 = ((1.0/32.0))*t219
        t229 = ((3.0/64.0))*alpha
        t230 = ((1.0/64.0))*t219
        t231 = 60*alpha
        t232 = 45*alpha
        t233 = ((15.0/2.0))*alpha
        t234 = ((15.0/16.0))*alpha
        t235 = ((9.0/32.0))*alpha
        t236 = ((1.0/128.0))*t219
        t237 = 448*alpha
        t238 = 560*alpha
        t239 = 280*alpha
        t240 = 35*alpha
        t241 = ((7.0/2.0))*alpha
        t242 = ((1.0/256.0))*t219
        t243 = 2880*alpha
        t244 = 5040*alpha
        t245 = 4200*alpha
        t246 = 1575*alpha
        t247 = ((315.0/2.0))*alpha
        t248 = ((1.0/512.0))*t219
        t249 = 16896*alpha
        t250 = 38016*alpha
        t251 = 44352*alpha
        t252 = 27720*alpha
        t253 = 8316*alpha
        t254 = ((1.0/1024.0))*t219
        t255 = math.pi*t221
        t256 = t219*(t223 - 3) + (3.0/2.0)
        t257 = t219*(t219*(15 - (15.0/4.0)*alpha) - 15) + (15.0/4.0)
        t258 = t219**2
        t259 = t255*t258
        t260 = ((35.0/4.0))*alpha
        t261 = t219**3
        t262 = t219*(t219*(t219*(t260 + (-105.0/2.0)) + (315.0/4.0)) + (-175.0/4.0)) + (35.0/4.0)
        t263 = t219**4
        t264 = t255*t263
        t265 = t219*(t219*(t219*(t219*((315.0/2.0) - (315.0/16.0)*alpha) - 315) + (2205.0/8.0)) + (-945.0/8.0)) + (315.0/16.0)
        t266 = t219**5
        t267 = t255*t266
        t268 = t219*(t219*(t219*(t219*(t219*(((693.0/16.0))*alpha + (-3465.0/8.0)) + (17325.0/16.0)) + (-10395.0/8.0)) + (3465.0/4.0)) + (-4851.0/16.0)) + (693.0/16.0)
        t269 = 12*phi*(chi + ((1.0/2.0))*dchi*phi)
        A_0_0 = t1*t2*t8
        A_0_1 = -t11*t7
        A_0_2 = -t14*t8
        A_0_3 = -t17*t8
        A_0_4 = -t18*t20
        A_0_5 = -t18*t22
        A_1_0 = -(5.0/2.0)*t24 - t29*t9*(kappa*(kappa*(t2 - 7) + (13.0/2.0)) + theta*(kappa*(kappa*(t27 + (-19.0/2.0)) + 5) + t26*(t2 + (-5.0/2.0))))
        A_1_1 = -t33*(kappa*(kappa*((21.0/2.0) - t30) + (-49.0/4.0)) + theta*(kappa*(kappa*((75.0/4.0) - t31) + (-41.0/2.0)) + t32*(kappa*((33.0/4.0) - t30) + (-15.0/2.0))))
        A_1_2 = -t36*(kappa*(kappa*(t34 + (-21.0/8.0)) + (59.0/16.0)) + theta*(kappa*(kappa*(t35 + (-93.0/16.0)) + (67.0/8.0)) + t32*(kappa*(t34 + (-51.0/16.0)) + (21.0/4.0))))
        A_1_3 = -t37*(kappa*(kappa*(t16 + (-7.0/16.0)) + (23.0/32.0)) + theta*(kappa*(kappa*(t13 + (-37.0/32.0)) + (31.0/16.0)) + t32*(kappa*(t16 + (-23.0/32.0)) + (27.0/16.0))))
        A_1_4 = -t40*(kappa*(kappa*(t38 + (-21.0/128.0)) + (79.0/256.0)) + theta*(kappa*(kappa*(t39 + (-129.0/256.0)) + (119.0/128.0)) + t32*(kappa*(t38 + (-87.0/256.0)) + (33.0/32.0))))
        A_1_5 = -t43*(kappa*(kappa*(t41 + (-21.0/256.0)) + (89.0/512.0)) + theta*(kappa*(kappa*(t38 + (-147.0/512.0)) + (145.0/256.0)) + t32*(kappa*(t41 + (-105.0/512.0)) + (195.0/256.0))))
        A_2_0 = -t33*(kappa*(kappa*(kappa*(kappa*(16 - t30) - 29) + (39.0/2.0)) + (-23.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*((103.0/2.0) - t44) - 72) + (141.0/4.0)) + (-7.0/2.0)) + theta*(t25*(kappa*(kappa*((117.0/2.0) - 18*kappa) - 57) + (63.0/4.0)) + theta*(t46*((7.0/2.0) - t30) + t47*(kappa*((53.0/2.0) - t44) - 14)))))
        A_2_1 = -t36*(kappa*(kappa*(kappa*(kappa*(t49 - 40) + (159.0/2.0)) + (-293.0/4.0)) + (479.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t50 + (-565.0/4.0)) + 252) + (-1705.0/8.0)) + (319.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t51 + (-735.0/4.0)) + (573.0/2.0)) + (-1707.0/8.0)) + (273.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t50 + (-415.0/4.0)) + 135) + (-329.0/4.0)) + (35.0/2.0)) + t26*(kappa*(kappa*(t49 + (-85.0/4.0)) + 21) + (-35.0/4.0)))))) - t48
        A_2_2 = -t37*(kappa*(kappa*(kappa*(kappa*(30 - t52) + (-519.0/8.0)) + (1173.0/16.0)) + (-2809.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*((1845.0/16.0) - t53) - 243) + (8619.0/32.0)) + (-2537.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*((2655.0/16.0) - t54) + (-2703.0/8.0)) + (11673.0/32.0)) + (-1671.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*((1695.0/16.0) - t53) + (-825.0/4.0)) + (1707.0/8.0)) + (-469.0/4.0)) + t32*(kappa*(kappa*(kappa*((405.0/16.0) - t52) + (-93.0/2.0)) + (357.0/8.0)) + (-175.0/8.0))))))
        A_2_3 = -t40*(kappa*(kappa*(kappa*(kappa*(t55 - 5) + (187.0/16.0)) + (-489.0/32.0)) + (1487.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t56 + (-665.0/32.0)) + (99.0/2.0)) + (-4209.0/64.0)) + (1615.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t52 + (-1035.0/32.0)) + (1269.0/16.0)) + (-6867.0/64.0)) + (2691.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t56 + (-715.0/32.0)) + (455.0/8.0)) + (-2547.0/32.0)) + (1017.0/16.0)) + t32*(kappa*(kappa*(kappa*(t55 + (-185.0/32.0)) + (123.0/8.0)) + (-729.0/32.0)) + (315.0/16.0))))))
        A_2_4 = -t43*(kappa*(kappa*(kappa*(kappa*(t57 + (-5.0/8.0)) + (201.0/128.0)) + (-587.0/256.0)) + (2131.0/1024.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t58 + (-715.0/256.0)) + (117.0/16.0)) + (-5713.0/512.0)) + (2627.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t59 + (-1185.0/256.0)) + (1677.0/128.0)) + (-10635.0/512.0)) + (1293.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t58 + (-865.0/256.0)) + (675.0/64.0)) + (-1169.0/64.0)) + (583.0/32.0)) + t32*(kappa*(kappa*(kappa*(t57 + (-235.0/256.0)) + (51.0/16.0)) + (-407.0/64.0)) + (495.0/64.0))))))
        A_2_5 = -t64*(kappa*(kappa*(kappa*(kappa*(t60 + (-3.0/16.0)) + (129.0/256.0)) + (-411.0/512.0)) + (1721.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t61 + (-459.0/512.0)) + (81.0/32.0)) + (-4431.0/1024.0)) + (2329.0/512.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t62 + (-801.0/512.0)) + (1275.0/256.0)) + (-9117.0/1024.0)) + (5235.0/512.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t61 + (-609.0/512.0)) + (561.0/128.0)) + (-4587.0/512.0)) + (2665.0/256.0)) + t32*(kappa*(kappa*(kappa*(t60 + (-171.0/512.0)) + (183.0/128.0)) + (-1833.0/512.0)) + (715.0/128.0))))))
        A_3_0 = -t36*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t27 - 29) + (159.0/2.0)) - 100) + (215.0/4.0)) + (-57.0/8.0)) + (-11.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t65 + (-299.0/2.0)) + 345) + (-1425.0/4.0)) + (305.0/2.0)) + (-249.0/16.0)) + (-9.0/8.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(t66 + (-625.0/2.0)) + 585) + (-1875.0/4.0)) + (575.0/4.0)) + (-135.0/16.0)) + theta*(t47*(kappa*(kappa*(kappa*(80*kappa - 335) + 480) + (-1075.0/4.0)) + 45) + theta*(t45*(kappa*(kappa*(t66 - 190) + (375.0/2.0)) + (-225.0/4.0)) + theta*(t68*(t27 + (-9.0/2.0)) + t69*(kappa*(t65 + (-103.0/2.0)) + 27)))))))
        A_3_1 = -t37*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((203.0/2.0) - t70) + (-1167.0/4.0)) + 422) + (-2549.0/8.0)) + (1803.0/16.0)) + (-337.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2191.0/4.0) - t71) + (-2841.0/2.0)) + (14931.0/8.0)) + (-5155.0/4.0)) + (13305.0/32.0)) + (-555.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((4865.0/4.0) - t72) - 2805) + (26265.0/8.0)) + (-16105.0/8.0)) + (18123.0/32.0)) + (-621.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2835.0/2.0) - t73) - 2850) + (23095.0/8.0)) + (-2995.0/2.0)) + (2673.0/8.0)) + (-63.0/4.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(910 - t72) + (-6195.0/4.0)) + (10365.0/8.0)) + (-1035.0/2.0)) + (567.0/8.0)) + theta*(t46*(kappa*(kappa*((161.0/4.0) - t70) + (-81.0/2.0)) + (63.0/4.0)) + t47*(kappa*(kappa*(kappa*((1211.0/4.0) - t71) + (-831.0/2.0)) + (1053.0/4.0)) - 63)))))))
        A_3_2 = -t40*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t75 + (-1015.0/8.0)) + (6105.0/16.0)) + (-1235.0/2.0)) + (18469.0/32.0)) + (-19563.0/64.0)) + (10307.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t76 + (-11445.0/16.0)) + (16335.0/8.0)) + (-101235.0/32.0)) + (45555.0/16.0)) + (-186759.0/128.0)) + (23793.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t77 + (-26775.0/16.0)) + (36045.0/8.0)) + (-212025.0/32.0)) + (181845.0/32.0)) + (-356481.0/128.0)) + (21639.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t78 + (-16625.0/8.0)) + 5235) + (-231125.0/32.0)) + (46495.0/8.0)) + (-42783.0/16.0)) + (4797.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t77 + (-5775.0/4.0)) + (53865.0/16.0)) + (-137175.0/32.0)) + (6315.0/2.0)) + (-21087.0/16.0)) + (4095.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t76 + (-8505.0/16.0)) + (9045.0/8.0)) + (-10365.0/8.0)) + 837) + (-4725.0/16.0)) + (315.0/8.0)) + t26*(kappa*(kappa*(kappa*(kappa*(t75 + (-1295.0/16.0)) + (615.0/4.0)) + (-1215.0/8.0)) + (315.0/4.0)) + (-315.0/16.0)))))))) - t74
        A_3_3 = -t43*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1015.0/16.0) - t79) + (-6375.0/32.0)) + (1415.0/4.0)) + (-24697.0/64.0)) + (33639.0/128.0)) + (-27161.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((11935.0/32.0) - t80) + (-18465.0/16.0)) + (129615.0/64.0)) + (-70015.0/32.0)) + (378489.0/256.0)) + (-75843.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((29225.0/32.0) - t81) + (-11115.0/4.0)) + (307725.0/64.0)) + (-328405.0/64.0)) + (878787.0/256.0)) + (-174303.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((19075.0/16.0) - t82) + (-14235.0/4.0)) + (387375.0/64.0)) + (-101735.0/16.0)) + (268467.0/64.0)) + (-52549.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(875 - t81) + (-81795.0/32.0)) + (272325.0/64.0)) + (-70015.0/16.0)) + (181113.0/64.0)) + (-34695.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((10955.0/32.0) - t80) + (-15615.0/16.0)) + (50595.0/32.0)) + (-12619.0/8.0)) + (31617.0/32.0)) + (-5859.0/16.0)) + t32*(kappa*(kappa*(kappa*(kappa*(kappa*((1785.0/32.0) - t79) + (-2475.0/16.0)) + (7745.0/32.0)) + (-1845.0/8.0)) + (4347.0/32.0)) + (-735.0/16.0))))))))
        A_3_4 = -t64*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t83 + (-1015.0/128.0)) + (6645.0/256.0)) + (-1595.0/32.0)) + (31429.0/512.0)) + (-51243.0/1024.0)) + (53927.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t84 + (-12425.0/256.0)) + (20595.0/128.0)) + (-159795.0/512.0)) + (99155.0/256.0)) + (-650787.0/2048.0)) + (172029.0/1024.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t85 + (-31675.0/256.0)) + (53295.0/128.0)) + (-418425.0/512.0)) + (524525.0/512.0)) + (-1733997.0/2048.0)) + (115515.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t86 + (-21525.0/128.0)) + (4605.0/8.0)) + (-587025.0/512.0)) + (186295.0/128.0)) + (-155643.0/128.0)) + (41785.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t85 + (-8225.0/64.0)) + (114765.0/256.0)) + (-465675.0/512.0)) + (9395.0/8.0)) + (-127407.0/128.0)) + (69465.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t84 + (-13405.0/256.0)) + (23865.0/128.0)) + (-24765.0/64.0)) + 512) + (-56859.0/128.0)) + (15741.0/64.0)) + t32*(kappa*(kappa*(kappa*(kappa*(kappa*(t83 + (-2275.0/256.0)) + (1035.0/32.0)) + (-4415.0/64.0)) + (3025.0/32.0)) + (-10989.0/128.0)) + (1617.0/32.0))))))))
        A_3_5 = -t92*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t87 + (-203.0/256.0)) + (1383.0/512.0)) + (-355.0/64.0)) + (7733.0/1024.0)) + (-14475.0/2048.0)) + (18457.0/4096.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t88 + (-2583.0/512.0)) + (4545.0/256.0)) + (-38355.0/1024.0)) + (26595.0/512.0)) + (-202545.0/4096.0)) + (65091.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t89 + (-6825.0/512.0)) + (6255.0/128.0)) + (-108825.0/1024.0)) + (154905.0/1024.0)) + (-599715.0/4096.0)) + (196905.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t90 + (-4795.0/256.0)) + (4605.0/64.0)) + (-166575.0/1024.0)) + (61155.0/256.0)) + (-243405.0/1024.0)) + (80915.0/512.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t89 + (-945.0/64.0)) + (30555.0/512.0)) + (-145125.0/1024.0)) + (55635.0/256.0)) + (-228915.0/1024.0)) + (39585.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t88 + (-3171.0/512.0)) + (6759.0/256.0)) + (-34065.0/512.0)) + (13911.0/128.0)) + (-30303.0/256.0)) + (10725.0/128.0)) + t32*(kappa*(kappa*(kappa*(kappa*(kappa*(t87 + (-553.0/512.0)) + (1245.0/256.0)) + (-6715.0/512.0)) + (1495.0/64.0)) + (-7293.0/256.0)) + (3003.0/128.0))))))))
        A_4_0 = -t37*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(46 - t93) - 170) + (637.0/2.0)) + (-2485.0/8.0)) + 140) + (-133.0/8.0)) + (-25.0/16.0)) + (-43.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((655.0/2.0) - t94) - 1064) + (6909.0/4.0)) - 1435) + (8645.0/16.0)) + (-105.0/2.0)) + (-127.0/32.0)) + (-11.0/16.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2009.0/2.0) - t95) - 2814) + (15435.0/4.0)) + (-10535.0/4.0)) + (12495.0/16.0)) + (-441.0/8.0)) + (-77.0/32.0)) + theta*(t47*(kappa*(kappa*(kappa*(kappa*(kappa*((3451.0/2.0) - t73) - 4060) + (9065.0/2.0)) + (-4795.0/2.0)) + (8015.0/16.0)) + (-77.0/4.0)) + theta*(t45*(kappa*(kappa*(kappa*(kappa*((3605.0/2.0) - t78) - 3430) + 2940) + (-8645.0/8.0)) + (1925.0/16.0)) + theta*(t69*(kappa*(kappa*(kappa*((2317.0/2.0) - t73) - 1680) + (3969.0/4.0)) + (-385.0/2.0)) + theta*(t67*(kappa*(kappa*((875.0/2.0) - t95) - 434) + (539.0/4.0)) + theta*(t97*((11.0/2.0) - t93) + t98*(kappa*((169.0/2.0) - t94) - 44)))))))))
        A_4_1 = -t40*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t53 - 207) + 787) + (-6371.0/4.0)) + (29361.0/16.0)) - 1180) + (5927.0/16.0)) + (-1029.0/32.0)) + (-581.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t99 + (-6057.0/4.0)) + 5260) + (-77877.0/8.0)) + (20559.0/2.0)) + (-194255.0/32.0)) + (6987.0/4.0)) + (-8805.0/64.0)) + (-277.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t100 + (-19215.0/4.0)) + 15099) + (-202083.0/8.0)) + (192633.0/8.0)) + (-409005.0/32.0)) + (52305.0/16.0)) + (-14271.0/64.0)) + (-363.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t101 + (-34461.0/4.0)) + 24206) + (-72107.0/2.0)) + (121485.0/4.0)) + (-448985.0/32.0)) + (24217.0/8.0)) + (-5247.0/32.0)) + (-99.0/16.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t102 + (-38115.0/4.0)) + 23555) + (-122325.0/4.0)) + (352905.0/16.0)) + (-269075.0/32.0)) + (11055.0/8.0)) + (-1485.0/32.0)) + theta*(t47*(kappa*(kappa*(kappa*(kappa*(kappa*(t101 + (-26523.0/4.0)) + 14112) + (-123837.0/8.0)) + (36309.0/4.0)) + (-20625.0/8.0)) + (495.0/2.0)) + theta*(t45*(kappa*(kappa*(kappa*(kappa*(t100 + (-11277.0/4.0)) + 5005) + (-35287.0/8.0)) + (7623.0/4.0)) + (-2475.0/8.0)) + theta*(t68*(kappa*(kappa*(t53 + (-261.0/4.0)) + 66) + (-99.0/4.0)) + t69*(kappa*(kappa*(kappa*(t99 + (-2655.0/4.0)) + 934) + (-2409.0/4.0)) + (297.0/2.0))))))))))
        A_4_2 = -t43*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1449.0/4.0) - t103) + (-5663.0/4.0)) + (49063.0/16.0)) + (-256875.0/64.0)) + (6451.0/2.0)) + (-97567.0/64.0)) + (46869.0/128.0)) + (-25589.0/1024.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((43533.0/16.0) - t104) - 10031) + (659323.0/32.0)) + (-205605.0/8.0)) + (2529487.0/128.0)) + (-143387.0/16.0)) + (528327.0/256.0)) + (-17077.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((142443.0/16.0) - t105) + (-123249.0/4.0)) + (1908893.0/32.0)) + (-2251725.0/32.0)) + (6564717.0/128.0)) + (-1412215.0/64.0)) + (1229541.0/256.0)) + (-18411.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((265041.0/16.0) - t106) + (-107009.0/2.0)) + (1550213.0/16.0)) + (-1712025.0/16.0)) + (9341509.0/128.0)) + (-937547.0/32.0)) + (376773.0/64.0)) + (-10131.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((306495.0/16.0) - t107) + (-229285.0/4.0)) + (769055.0/8.0)) + (-6275955.0/64.0)) + (7864855.0/128.0)) + (-358685.0/16.0)) + (255255.0/64.0)) + (-11385.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((225351.0/16.0) - t106) - 38682) + (1897231.0/32.0)) + (-876855.0/16.0)) + (245379.0/8.0)) + (-38863.0/4.0)) + (44847.0/32.0)) + (-693.0/16.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((102753.0/16.0) - t105) + (-63959.0/4.0)) + (703493.0/32.0)) + (-143115.0/8.0)) + (68277.0/8.0)) + (-17127.0/8.0)) + (6237.0/32.0)) + theta*(t46*(kappa*(kappa*(kappa*(kappa*((2961.0/16.0) - t103) - 357) + (2849.0/8.0)) + (-1485.0/8.0)) + (693.0/16.0)) + t47*(kappa*(kappa*(kappa*(kappa*(kappa*((26523.0/16.0) - t104) + (-7357.0/2.0)) + (35287.0/8.0)) + (-12045.0/4.0)) + (17919.0/16.0)) + (-693.0/4.0))))))))))
        A_4_3 = -t108 - t64*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t109 + (-2415.0/8.0)) + (9695.0/8.0)) + (-89215.0/32.0)) + (517665.0/128.0)) - 3820) + (298051.0/128.0)) + (-221577.0/256.0)) + (344987.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t77 + (-74445.0/32.0)) + (18095.0/2.0)) + (-1296365.0/64.0)) + (459135.0/16.0)) + (-6795835.0/256.0)) + (508231.0/32.0)) + (-2971677.0/512.0)) + (284203.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t110 + (-250635.0/32.0)) + (235515.0/8.0)) + (-4092235.0/64.0)) + (5641125.0/64.0)) + (-20361585.0/256.0)) + (5952545.0/128.0)) + (-8515623.0/512.0)) + (796095.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t111 + (-481425.0/32.0)) + (218015.0/4.0)) - 114415) + (4888345.0/32.0)) + (-34239045.0/256.0)) + (4861441.0/64.0)) + (-6761845.0/256.0)) + (612215.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t112 + (-576975.0/32.0)) + (502075.0/8.0)) + (-4055975.0/32.0)) + (20855345.0/128.0)) + (-35174775.0/256.0)) + (4808885.0/64.0)) + (-6436895.0/256.0)) + (556325.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t111 + (-441735.0/32.0)) + 45990) + (-5686205.0/64.0)) + (3491005.0/32.0)) + (-5612805.0/64.0)) + (728977.0/16.0)) + (-923263.0/64.0)) + (73953.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t110 + (-210945.0/32.0)) + (167405.0/8.0)) + (-2456615.0/64.0)) + (1425025.0/32.0)) + (-2150615.0/64.0)) + (259523.0/16.0)) + (-301389.0/64.0)) + (21021.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t77 + (-57435.0/32.0)) + (21595.0/4.0)) + (-297955.0/32.0)) + (160735.0/16.0)) + (-222145.0/32.0)) + (23925.0/8.0)) + (-23793.0/32.0)) + (1155.0/16.0)) + t26*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t109 + (-6825.0/32.0)) + (2415.0/4.0)) + (-30905.0/32.0)) + (15125.0/16.0)) + (-18315.0/32.0)) + (1617.0/8.0)) + (-1155.0/32.0))))))))))
        A_4_4 = -t92*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((7245.0/64.0) - t113) + (-29855.0/64.0)) + (289975.0/256.0)) + (-1833495.0/1024.0)) + (61405.0/32.0)) + (-1437487.0/1024.0)) + (1404789.0/2048.0)) + (-3425129.0/16384.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((229005.0/256.0) - t114) + (-58415.0/16.0)) + (4503135.0/512.0)) + (-1767705.0/128.0)) + (30137935.0/2048.0)) + (-2742267.0/256.0)) + (21349131.0/4096.0)) + (-3240265.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((791595.0/256.0) - t115) + (-799365.0/64.0)) + (15269625.0/512.0)) + (-23791845.0/512.0)) + (100722285.0/2048.0)) + (-36437955.0/1024.0)) + (70554801.0/4096.0)) + (-2663319.0/512.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1563345.0/256.0) - t116) + (-780605.0/32.0)) + (14763455.0/256.0)) + (-22796865.0/256.0)) + (191449245.0/2048.0)) + (-34372527.0/512.0)) + (16529361.0/512.0)) + (-2480255.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1929375.0/256.0) - t117) + (-1903825.0/64.0)) + (4450425.0/64.0)) + (-108789975.0/1024.0)) + (226127775.0/2048.0)) + (-10053945.0/128.0)) + (19173675.0/512.0)) + (-5704375.0/512.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1523655.0/256.0) - t116) + (-185535.0/8.0)) + (27404475.0/512.0)) + (-20669355.0/256.0)) + (662895.0/8.0)) + (-1862991.0/32.0)) + (7022073.0/256.0)) + (-1032603.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((751905.0/256.0) - t115) + (-722435.0/64.0)) + (13144985.0/512.0)) + (-2440515.0/64.0)) + (616045.0/16.0)) + (-1702073.0/64.0)) + (3153051.0/256.0)) + (-227535.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((211995.0/256.0) - t114) + (-100345.0/32.0)) + (448875.0/64.0)) + (-327045.0/32.0)) + (1292285.0/128.0)) + (-217635.0/32.0)) + (196119.0/64.0)) + (-27489.0/32.0)) + t32*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((26145.0/256.0) - t113) + (-3045.0/8.0)) + (53445.0/64.0)) + (-76035.0/64.0)) + (145695.0/128.0)) + (-11781.0/16.0)) + (20097.0/64.0)) + (-10395.0/128.0))))))))))
        A_4_5 = -t124*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t118 + (-1449.0/128.0)) + (6125.0/128.0)) + (-62461.0/512.0)) + (425175.0/2048.0)) + (-7895.0/32.0)) + (425785.0/2048.0)) + (-506427.0/4096.0)) + (1634141.0/32768.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t119 + (-46935.0/512.0)) + (12509.0/32.0)) + (-1027747.0/1024.0)) + (439785.0/256.0)) + (-8403505.0/4096.0)) + (888821.0/512.0)) + (-8486163.0/8192.0)) + (1716205.0/4096.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t120 + (-166257.0/512.0)) + (178941.0/128.0)) + (-3704645.0/1024.0)) + (6383895.0/1024.0)) + (-30671955.0/4096.0)) + (13041943.0/2048.0)) + (-31252137.0/8192.0)) + (6346335.0/4096.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t121 + (-336483.0/512.0)) + (182945.0/64.0)) + (-1910755.0/256.0)) + (6637155.0/512.0)) + (-64220535.0/4096.0)) + (13736607.0/1024.0)) + (-33088269.0/4096.0)) + (6745271.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t122 + (-425565.0/512.0)) + (467845.0/128.0)) + (-4936015.0/512.0)) + (34610415.0/2048.0)) + (-84431325.0/4096.0)) + (18198525.0/1024.0)) + (-44119095.0/4096.0)) + (4525285.0/1024.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t121 + (-344421.0/512.0)) + (5985.0/2.0)) + (-8175307.0/1024.0)) + (7245315.0/512.0)) + (-17861895.0/1024.0)) + (3888213.0/256.0)) + (-4755399.0/512.0)) + (981825.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t120 + (-174195.0/512.0)) + (196091.0/128.0)) + (-4239137.0/1024.0)) + (3807405.0/512.0)) + (-9514685.0/1024.0)) + (1049459.0/128.0)) + (-2599077.0/512.0)) + (543543.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t119 + (-50337.0/512.0)) + (28693.0/64.0)) + (-629195.0/512.0)) + (574275.0/256.0)) + (-730565.0/256.0)) + (164333.0/64.0)) + (-414843.0/256.0)) + (87945.0/128.0)) + t32*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t118 + (-6363.0/512.0)) + (3675.0/64.0)) + (-81865.0/512.0)) + (38085.0/128.0)) + (-99255.0/256.0)) + (23023.0/64.0)) + (-60489.0/256.0)) + (27027.0/256.0))))))))))
        A_5_0 = -t40*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t31 - 67) + (625.0/2.0)) - 783) + (2247.0/2.0)) + (-7203.0/8.0)) + (5607.0/16.0)) + (-75.0/2.0)) + (-213.0/64.0)) + (-93.0/128.0)) + (-53.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t66 + (-1219.0/2.0)) + 2565) + (-22977.0/4.0)) + 7287) + (-81585.0/16.0)) + (13671.0/8.0)) + (-4965.0/32.0)) + (-369.0/32.0)) + (-537.0/256.0)) + (-65.0/128.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t125 + (-4941.0/2.0)) + 9270) + (-73143.0/4.0)) + (40257.0/2.0)) + (-191835.0/16.0)) + (26649.0/8.0)) + (-7695.0/32.0)) + (-837.0/64.0)) + (-351.0/256.0)) + theta*(t47*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t126 - 5862) + 19320) + (-131733.0/4.0)) + 30660) + (-119805.0/8.0)) + (6489.0/2.0)) + (-5295.0/32.0)) + (-39.0/8.0)) + theta*(t45*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t101 - 8988) + 25515) + (-146475.0/4.0)) + (55545.0/2.0)) + (-41895.0/4.0)) + (25263.0/16.0)) + (-1365.0/32.0)) + theta*(t69*(kappa*(kappa*(kappa*(kappa*(kappa*(1512*kappa - 9261) + 22050) + (-102627.0/4.0)) + 14931) + (-62181.0/16.0)) + (2457.0/8.0)) + theta*(t67*(kappa*(kappa*(kappa*(kappa*(t101 - 6447) + 12390) + (-44037.0/4.0)) + (8799.0/2.0)) + (-9555.0/16.0)) + theta*(t98*(kappa*(kappa*(kappa*(t126 - 2958) + 4320) + (-10503.0/4.0)) + 546) + theta*(t96*(kappa*(kappa*(t125 - 837) + (1665.0/2.0)) + (-1053.0/4.0)) + theta*(t127*theta*(t31 + (-13.0/2.0)) + t128*(kappa*(t66 + (-251.0/2.0)) + 65)))))))))))
        A_5_1 = -t43*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((737.0/2.0) - t129) + (-7005.0/4.0)) + (9211.0/2.0)) + (-29137.0/4.0)) + (112357.0/16.0)) + (-126287.0/32.0)) + (4465.0/4.0)) + (-11489.0/128.0)) + (-1577.0/256.0)) + (-535.0/512.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((13651.0/4.0) - t130) + (-29985.0/2.0)) + (291247.0/8.0)) + (-106305.0/2.0)) + (1514149.0/32.0)) + (-392959.0/16.0)) + (409935.0/64.0)) + (-30221.0/64.0)) + (-15055.0/512.0)) + (-1147.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((56529.0/4.0) - t131) + (-113985.0/2.0)) + (1014273.0/8.0)) + (-677043.0/4.0)) + (4398779.0/32.0)) + (-259329.0/4.0)) + (975885.0/64.0)) + (-127913.0/128.0)) + (-27501.0/512.0)) + (-1677.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(34419 - t132) - 126360) + (2040177.0/8.0)) - 307566) + (3587339.0/16.0)) + (-375641.0/4.0)) + (1232495.0/64.0)) + (-17059.0/16.0)) + (-2951.0/64.0)) + (-143.0/32.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(54516 - t133) + (-360675.0/2.0)) + (2609103.0/8.0)) + (-1398579.0/4.0)) + (1789235.0/8.0)) + (-2572507.0/32.0)) + (869925.0/64.0)) + (-9191.0/16.0)) + (-1001.0/64.0)) + theta*(t47*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((117117.0/2.0) - t134) - 172305) + (2197755.0/8.0)) + (-512001.0/2.0)) + (4445329.0/32.0)) + (-648165.0/16.0)) + (162435.0/32.0)) + (-1001.0/8.0)) + theta*(t45*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((86163.0/2.0) - t133) - 110880) + (1219197.0/8.0)) + (-477645.0/4.0)) + (1664579.0/32.0)) + (-176995.0/16.0)) + (25025.0/32.0)) + theta*(t69*(kappa*(kappa*(kappa*(kappa*(kappa*(21351 - t132) - 46980) + (430923.0/8.0)) - 33627) + (84721.0/8.0)) + (-5005.0/4.0)) + theta*(t67*(kappa*(kappa*(kappa*(kappa*((13563.0/2.0) - t131) + (-49365.0/4.0)) + (89577.0/8.0)) - 5031) + (7007.0/8.0)) + theta*(t97*(kappa*(kappa*((385.0/4.0) - t129) + (-195.0/2.0)) + (143.0/4.0)) + t98*(kappa*(kappa*(kappa*((4939.0/4.0) - t130) + (-3525.0/2.0)) + (4589.0/4.0)) - 286)))))))))))
        A_5_2 = -t64*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t135 + (-6633.0/8.0)) + (64215.0/16.0)) + (-88281.0/8.0)) + (303157.0/16.0)) + (-1342505.0/64.0)) + (1899969.0/128.0)) + (-101545.0/16.0)) + (719809.0/512.0)) + (-92823.0/1024.0)) + (-10291.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t136 + (-125037.0/16.0)) + (285795.0/8.0)) + (-2976147.0/32.0)) + (1213189.0/8.0)) + (-20468095.0/128.0)) + (6915105.0/64.0)) + (-11312495.0/256.0)) + (2396141.0/256.0)) + (-1175319.0/2048.0)) + (-30535.0/1024.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t137 + (-528363.0/16.0)) + (283995.0/2.0)) + (-11149893.0/32.0)) + (8585307.0/16.0)) + (-68518685.0/128.0)) + (21926265.0/64.0)) + (-33975405.0/256.0)) + (13596833.0/512.0)) + (-3121161.0/2048.0)) + (-36945.0/512.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t138 + (-329373.0/4.0)) + 331515) + (-24401547.0/32.0)) + (2203251.0/2.0)) + (-65984495.0/64.0)) + (9894255.0/16.0)) + (-57304145.0/256.0)) + (2659899.0/64.0)) + (-279039.0/128.0)) + (-5915.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t139 + (-268191.0/2.0)) + (4021605.0/8.0)) + (-34454133.0/32.0)) + (23149707.0/16.0)) + (-40207265.0/32.0)) + (89105625.0/128.0)) + (-59102155.0/256.0)) + (309337.0/8.0)) + (-227331.0/128.0)) + (-7865.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t140 + (-1191267.0/8.0)) + (2065455.0/4.0)) + (-32679045.0/32.0)) + (10100601.0/8.0)) + (-128319331.0/128.0)) + (32167695.0/64.0)) + (-9481185.0/64.0)) + (85267.0/4.0)) + (-100815.0/128.0)) + (-1287.0/64.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t139 + (-912681.0/8.0)) + (1451835.0/4.0)) + (-20983347.0/32.0)) + (11759853.0/16.0)) + (-66895325.0/128.0)) + (7355481.0/32.0)) + (-3660475.0/64.0)) + (205205.0/32.0)) + (-19305.0/128.0)) + theta*(t47*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t138 + (-237897.0/4.0)) + 171810) + (-8943993.0/32.0)) + (1112883.0/4.0)) + (-2747765.0/16.0)) + (503451.0/8.0)) + (-382525.0/32.0)) + (6435.0/8.0)) + theta*(t45*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t137 + (-161271.0/8.0)) + (834615.0/16.0)) + (-2396547.0/32.0)) + 64188) + (-522925.0/16.0)) + (144573.0/16.0)) + (-32175.0/32.0)) + theta*(t68*(kappa*(kappa*(kappa*(kappa*(t135 + (-5643.0/16.0)) + (2745.0/4.0)) + (-5499.0/8.0)) + (715.0/2.0)) + (-1287.0/16.0)) + t69*(kappa*(kappa*(kappa*(kappa*(kappa*(t136 + (-64053.0/16.0)) + (72855.0/8.0)) + (-89577.0/8.0)) + 7852) + (-47905.0/16.0)) + (3861.0/8.0))))))))))))
        A_5_3 = -t92*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((15477.0/16.0) - t141) + (-152565.0/32.0)) + (218547.0/16.0)) + (-805525.0/32.0)) + (3982937.0/128.0)) + (-6659511.0/256.0)) + (460573.0/32.0)) + (-5061877.0/1024.0)) + (1841379.0/2048.0)) + (-197759.0/4096.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((296835.0/32.0) - t142) + (-704025.0/16.0)) + (7792155.0/64.0)) + (-3478405.0/16.0)) + (66843525.0/256.0)) + (-27212295.0/128.0)) + (58764155.0/512.0)) + (-19716753.0/512.0)) + (28011009.0/4096.0)) + (-728579.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1278585.0/32.0) - t143) + (-2912175.0/16.0)) + (31046085.0/64.0)) + (-26769015.0/32.0)) + (248972115.0/256.0)) + (-49150125.0/64.0)) + (206167185.0/512.0)) + (-134455629.0/1024.0)) + (92677419.0/4096.0)) + (-2314287.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((814275.0/8.0) - t144) - 444150) + (72743265.0/64.0)) + (-7542675.0/4.0)) + (270383295.0/128.0)) + (-51491265.0/32.0)) + (416973935.0/512.0)) + (-32801167.0/128.0)) + (21742971.0/512.0)) + (-515525.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(169785 - t145) + (-11322675.0/16.0)) + (110874015.0/64.0)) + (-88068015.0/32.0)) + (189033915.0/64.0)) + (-551805555.0/256.0)) + (534694405.0/512.0)) + (-40175583.0/128.0)) + (25266705.0/512.0)) + (-556855.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((3099789.0/16.0) - t146) + (-6149745.0/8.0)) + (114700131.0/64.0)) + (-43368885.0/16.0)) + (708265257.0/256.0)) + (-245309085.0/128.0)) + (224896833.0/256.0)) + (-15894417.0/64.0)) + (9275643.0/256.0)) + (-184041.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2449755.0/16.0) - t145) + (-2304225.0/4.0)) + (81410805.0/64.0)) + (-58184385.0/32.0)) + (447524595.0/256.0)) + (-145262145.0/128.0)) + (123847115.0/256.0)) + (-8031751.0/64.0)) + (4178889.0/256.0)) + (-69069.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((661815.0/8.0) - t144) + (-587475.0/2.0)) + (39050235.0/64.0)) + (-6531735.0/8.0)) + (46703895.0/64.0)) + (-13947015.0/32.0)) + (10763545.0/64.0)) + (-613041.0/16.0)) + (261261.0/64.0)) + (-3003.0/32.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((467775.0/16.0) - t143) + (-3116925.0/32.0)) + (12074265.0/64.0)) + (-1866375.0/8.0)) + (12174645.0/64.0)) + (-3250845.0/32.0)) + (2168595.0/64.0)) + (-99099.0/16.0)) + (27027.0/64.0)) + theta*(t46*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((18249.0/32.0) - t141) + (-26145.0/16.0)) + (84609.0/32.0)) + (-10465.0/4.0)) + (51051.0/32.0)) + (-9009.0/16.0)) + (3003.0/32.0)) + t47*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((195195.0/32.0) - t142) + (-302925.0/16.0)) + (1081395.0/32.0)) + (-151655.0/4.0)) + (876785.0/32.0)) + (-199485.0/16.0)) + (105105.0/32.0)) + (-3003.0/8.0))))))))))))
        A_5_4 = -t124*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t148 + (-77385.0/128.0)) + (776475.0/256.0)) + (-1155525.0/128.0)) + (4531765.0/256.0)) + (-24553865.0/1024.0)) + (46756845.0/2048.0)) + (-3891985.0/256.0)) + (56306689.0/8192.0)) + (-32250903.0/16384.0)) + (9958457.0/32768.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t149 + (-1509585.0/256.0)) + (3705975.0/128.0)) + (-43298115.0/512.0)) + (20876485.0/128.0)) + (-445815755.0/2048.0)) + (209441325.0/1024.0)) + (-551219375.0/4096.0)) + (246478381.0/4096.0)) + (-558918627.0/32768.0)) + (42690101.0/16384.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t150 + (-6621615.0/256.0)) + (7945875.0/64.0)) + (-181943685.0/512.0)) + (172270035.0/256.0)) + (-1809052105.0/2048.0)) + (837020535.0/1024.0)) + (-2172132525.0/4096.0)) + (1917168913.0/8192.0)) + (-2146697205.0/32768.0)) + (40455411.0/4096.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t151 + (-4300065.0/64.0)) + (5038425.0/16.0)) + (-451479735.0/512.0)) + (52361715.0/32.0)) + (-2158281895.0/1024.0)) + (490530355.0/256.0)) + (-5007410325.0/4096.0)) + (543701739.0/1024.0)) + (-149864459.0/1024.0)) + (11105937.0/512.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t152 + (-3662505.0/32.0)) + (66954825.0/128.0)) + (-732335625.0/512.0)) + (664277355.0/256.0)) + (-1674622285.0/512.0)) + (5963958245.0/2048.0)) + (-7457927575.0/4096.0)) + (99237327.0/128.0)) + (-214569947.0/1024.0)) + (31097825.0/1024.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t153 + (-17099775.0/128.0)) + (38047275.0/64.0)) + (-810992385.0/512.0)) + (358574265.0/128.0)) + (-7052400215.0/2048.0)) + (3062253075.0/1024.0)) + (-933799965.0/512.0)) + (48464745.0/64.0)) + (-204247473.0/1024.0)) + (14344863.0/512.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t152 + (-13849605.0/128.0)) + (29954925.0/64.0)) + (-620581815.0/512.0)) + (533163645.0/256.0)) + (-5090911105.0/2048.0)) + (536135285.0/256.0)) + (-633718575.0/512.0)) + (127273111.0/256.0)) + (-129437711.0/1024.0)) + (4343339.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t151 + (-3842685.0/64.0)) + 252000) + (-323781885.0/512.0)) + (67280115.0/64.0)) + (-155063405.0/128.0)) + (62903495.0/64.0)) + (-142740275.0/256.0)) + (13696241.0/64.0)) + (-6615895.0/128.0)) + (412269.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t150 + (-2796255.0/128.0)) + (22725675.0/256.0)) + (-110133135.0/512.0)) + (2752785.0/8.0)) + (-48633865.0/128.0)) + (37599795.0/128.0)) + (-40356225.0/256.0)) + (3624049.0/64.0)) + (-806949.0/64.0)) + (351351.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t149 + (-1204665.0/256.0)) + (2364075.0/128.0)) + (-2753625.0/64.0)) + (263095.0/4.0)) + (-8814015.0/128.0)) + (3195595.0/64.0)) + (-1583725.0/64.0)) + (256113.0/32.0)) + (-393393.0/256.0)) + (15015.0/128.0)) + t26*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t148 + (-116655.0/256.0)) + (55125.0/32.0)) + (-245595.0/64.0)) + (88865.0/16.0)) + (-694785.0/128.0)) + (115115.0/32.0)) + (-100815.0/64.0)) + (27027.0/64.0)) + (-15015.0/256.0)))))))))))) - t147
        A_5_5 = -t154*t29*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((46431.0/256.0) - t155) + (-474075.0/512.0)) + (730989.0/256.0)) + (-3029551.0/512.0)) + (17748059.0/2048.0)) + (-37588281.0/4096.0)) + (3612415.0/512.0)) + (-63683743.0/16384.0)) + (48570153.0/32768.0)) + (-23785745.0/65536.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((920997.0/512.0) - t156) + (-2335095.0/256.0)) + (28640241.0/1024.0)) + (-14764351.0/256.0)) + (344489635.0/4096.0)) + (-181704393.0/2048.0)) + (556919345.0/8192.0)) + (-305887091.0/8192.0)) + (930731319.0/65536.0)) + (-113663117.0/32768.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((4110183.0/512.0) - t157) + (-10347435.0/256.0)) + (126133119.0/1024.0)) + (-129340701.0/512.0)) + (1501627085.0/4096.0)) + (-49287867.0/128.0)) + (2407589235.0/8192.0)) + (-2635332983.0/16384.0)) + (3996870549.0/65536.0)) + (-486608535.0/32768.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2717253.0/128.0) - t158) + (-1697535.0/16.0)) + (328884759.0/1024.0)) + (-41902665.0/64.0)) + (1935274565.0/2048.0)) + (-505620927.0/512.0)) + (6146142985.0/8192.0)) + (-837380605.0/2048.0)) + (1265207595.0/8192.0)) + (-153485437.0/4096.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1178793.0/32.0) - t159) + (-46765845.0/256.0)) + (562215465.0/1024.0)) + (-569211405.0/512.0)) + (1632782165.0/1024.0)) + (-6785414349.0/4096.0)) + (10253513795.0/8192.0)) + (-1389801273.0/2048.0)) + (2090078493.0/8192.0)) + (-126196735.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((11220363.0/256.0) - t160) + (-27595575.0/128.0)) + (658334061.0/1024.0)) + (-330765183.0/256.0)) + (7535650759.0/4096.0)) + (-3887352147.0/2048.0)) + (5835088665.0/4096.0)) + (-785864247.0/1024.0)) + (587409867.0/2048.0)) + (-70533729.0/1024.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((9270261.0/256.0) - t159) + (-5651415.0/32.0)) + (534726171.0/1024.0)) + (-532788627.0/512.0)) + (6018156725.0/4096.0)) + (-3078634041.0/2048.0)) + (4583023795.0/4096.0)) + (-306108859.0/512.0)) + (454061025.0/2048.0)) + (-54095951.0/1024.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2625777.0/128.0) - t158) + (-3172995.0/32.0)) + (297455949.0/1024.0)) + (-73386789.0/128.0)) + (820748635.0/1024.0)) + (-415571271.0/512.0)) + (306073945.0/512.0)) + (-40447549.0/128.0)) + (59358039.0/512.0)) + (-6997705.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1952181.0/256.0) - t157) + (-18696195.0/512.0)) + (108442719.0/1024.0)) + (-26463465.0/128.0)) + (292473965.0/1024.0)) + (-73097517.0/256.0)) + (106186995.0/512.0)) + (-6912139.0/64.0)) + (19972095.0/512.0)) + (-4629339.0/512.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((860013.0/512.0) - t156) + (-2038995.0/256.0)) + (11696895.0/512.0)) + (-2818865.0/64.0)) + (15355025.0/256.0)) + (-7549149.0/128.0)) + (10757695.0/256.0)) + (-684827.0/32.0)) + (3859713.0/512.0)) + (-435435.0/256.0)) + t32*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((85239.0/512.0) - t155) + (-200025.0/256.0)) + (1133685.0/512.0)) + (-134645.0/32.0)) + (1441251.0/256.0)) + (-693147.0/128.0)) + (960245.0/256.0)) + (-235521.0/128.0)) + (315315.0/512.0)) + (-33033.0/256.0))))))))))))
        sB_0 = -t162
        sB_1 = 0.0
        sB_2 = 0.0
        sB_3 = 0.0
        sB_4 = 0.0
        sB_5 = 0.0
        sA_0 = t162*(alpha*t165 + t165 + theta - 1) + t170*(t10*t166 + t168*t169)
        sA_1 = t170*(t169*t176 - t169*(kappa*t174 - t172*t173)) + t171
        sA_2 = t170*(t169*t182 - t169*(t172*(((15.0/8.0))*t178 + t180*t45) + t177))
        sA_3 = t170*(t169*t188 - t169*(t172*(t69*(-kappa*t184 + (-315.0/16.0)) + theta*(-(105.0/32.0)*t185 + t67*((245.0/16.0) - t79))) + t183))
        sA_4 = t170*(t169*t194 - t169*(t172*(t67*(kappa*(kappa*t190 + (945.0/8.0)) + (-2205.0/32.0)) + theta*(t98*(kappa*(((1575.0/64.0))*kappa + (-2835.0/32.0)) + (315.0/4.0)) + theta*(((315.0/64.0))*t191 + t96*(((4725.0/256.0))*kappa + (-8505.0/256.0))))) + t189))
        sA_5 = t170*(t169*t200 - t169*(t172*(t98*(kappa*(kappa*(-kappa*t197 + (-51975.0/128.0)) + (31185.0/64.0)) + (-3465.0/16.0)) + theta*(t96*(kappa*(kappa*((38115.0/128.0) - t148) + (-17325.0/32.0)) + (10395.0/32.0)) + theta*(t128*(kappa*((114345.0/512.0) - (31185.0/512.0)*kappa) + (-51975.0/256.0)) + theta*(t127*((7623.0/128.0) - (2079.0/64.0)*kappa) - (3465.0/512.0)*t198)))) + t195))
        sC_0 = t162*(alpha*t202 + alpha*t203 + t202 + t203 - t204 + theta) + t168*t201
        sC_1 = t171*t204 + t176*t201
        sC_2 = t182*t201
        sC_3 = t188*t201
        sC_4 = t194*t201
        sC_5 = t200*t201
        K_0_0 = t11*t205
        K_0_1 = t14*t206*t3
        K_0_2 = t17*t206*t207
        K_0_3 = t20*t208*t209
        K_0_4 = t209*t210*t22
        K_1_0 = -t12*t212*(kappa*(kappa*(t30 + (-9.0/4.0)) + (-3.0/4.0)) + theta*(3*t211 + t25*(t31 + (-9.0/4.0))))
        K_1_1 = -t15*t214*(kappa*(kappa*(-t34 + (-9.0/16.0)) + (-9.0/16.0)) + theta*(-t175 + t25*(-t35 + (-9.0/16.0))))
        K_1_2 = -t19*t215*(kappa*(kappa*(-t16 + (-9.0/32.0)) + (-15.0/32.0)) + theta*(-(1.0/8.0)*t211 + t25*(-t13 + (-9.0/32.0))))
        K_1_3 = -t21*t216*(kappa*(kappa*(-t38 + (-45.0/256.0)) + (-105.0/256.0)) + theta*(-(3.0/64.0)*t211 + t25*(-t39 + (-45.0/256.0))))
        K_1_4 = -t217*t42*(kappa*(kappa*(-t41 + (-63.0/512.0)) + (-189.0/512.0)) + theta*(-(3.0/128.0)*t211 + t25*(-t38 + (-63.0/512.0))))
        K_2_0 = -t15*t212*(kappa*(kappa*(kappa*(kappa*((75.0/4.0) - t49) + (-15.0/2.0)) + (-15.0/8.0)) + (-15.0/16.0)) + theta*(t25*(kappa*(kappa*((225.0/4.0) - t50) - 15) + (-15.0/8.0)) + theta*(t47*(kappa*((225.0/4.0) - t51) + (-15.0/2.0)) + theta*(-(15.0/2.0)*t178 + t45*((75.0/4.0) - t50)))))
        K_2_1 = -t19*t214*(kappa*(kappa*(kappa*(kappa*(t52 + (-75.0/16.0)) + (-15.0/8.0)) + (-45.0/32.0)) + (-75.0/64.0)) + theta*(t25*(kappa*(kappa*(t53 + (-225.0/16.0)) + (-15.0/4.0)) + (-45.0/32.0)) + theta*(t47*(kappa*(t54 + (-225.0/16.0)) + (-15.0/8.0)) + theta*(((45.0/8.0))*t178 + t45*(t53 + (-75.0/16.0))))))
        K_2_2 = -t21*t215*(kappa*(kappa*(kappa*(kappa*(-t55 + (-25.0/32.0)) + (-15.0/16.0)) + (-75.0/64.0)) + (-175.0/128.0)) + theta*(t25*(kappa*(kappa*(-t56 + (-75.0/32.0)) + (-15.0/8.0)) + (-75.0/64.0)) + theta*(t47*(kappa*(-t52 + (-75.0/32.0)) + (-15.0/16.0)) + theta*(-t181 + t45*(-t56 + (-25.0/32.0))))))
        K_2_3 = -t216*t42*(kappa*(kappa*(kappa*(kappa*(-t57 + (-75.0/256.0)) + (-75.0/128.0)) + (-525.0/512.0)) + (-1575.0/1024.0)) + theta*(t25*(kappa*(kappa*(-t58 + (-225.0/256.0)) + (-75.0/64.0)) + (-525.0/512.0)) + theta*(t47*(kappa*(-t59 + (-225.0/256.0)) + (-75.0/128.0)) + theta*(-(15.0/128.0)*t178 + t45*(-t58 + (-75.0/256.0))))))
        K_2_4 = -t217*t63*(kappa*(kappa*(kappa*(kappa*(-t60 + (-75.0/512.0)) + (-105.0/256.0)) + (-945.0/1024.0)) + (-3465.0/2048.0)) + theta*(t25*(kappa*(kappa*(-t61 + (-225.0/512.0)) + (-105.0/128.0)) + (-945.0/1024.0)) + theta*(t47*(kappa*(-t62 + (-225.0/512.0)) + (-105.0/256.0)) + theta*(-(9.0/256.0)*t178 + t45*(-t61 + (-75.0/512.0))))))
        K_3_0 = -t19*t212*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t70 + (-245.0/4.0)) + (315.0/4.0)) + (-175.0/8.0)) + (-35.0/8.0)) + (-63.0/32.0)) + (-35.0/32.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(t71 + (-1225.0/4.0)) + 315) + (-525.0/8.0)) + (-35.0/4.0)) + (-63.0/32.0)) + theta*(t47*(kappa*(kappa*(kappa*(t72 + (-1225.0/2.0)) + (945.0/2.0)) + (-525.0/8.0)) + (-35.0/8.0)) + theta*(t45*(kappa*(kappa*(t73 + (-1225.0/2.0)) + 315) + (-175.0/8.0)) + theta*(t69*(kappa*(t72 + (-1225.0/4.0)) + (315.0/4.0)) + theta*(14*t185 + t67*(t71 + (-245.0/4.0))))))))
        K_3_1 = -t21*t214*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((735.0/16.0) - t75) + (-315.0/16.0)) + (-175.0/32.0)) + (-105.0/32.0)) + (-315.0/128.0)) + (-245.0/128.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*((3675.0/16.0) - t76) + (-315.0/4.0)) + (-525.0/32.0)) + (-105.0/16.0)) + (-315.0/128.0)) + theta*(t47*(kappa*(kappa*(kappa*((3675.0/8.0) - t77) + (-945.0/8.0)) + (-525.0/32.0)) + (-105.0/32.0)) + theta*(t45*(kappa*(kappa*((3675.0/8.0) - t78) + (-315.0/4.0)) + (-175.0/32.0)) + theta*(t69*(kappa*((3675.0/16.0) - t77) + (-315.0/16.0)) + theta*(-(35.0/2.0)*t185 + t67*((735.0/16.0) - t76)))))))
        K_3_2 = -t215*t42*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t79 + (-245.0/32.0)) + (-105.0/32.0)) + (-175.0/64.0)) + (-175.0/64.0)) + (-735.0/256.0)) + (-735.0/256.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(t80 + (-1225.0/32.0)) + (-105.0/8.0)) + (-525.0/64.0)) + (-175.0/32.0)) + (-735.0/256.0)) + theta*(t47*(kappa*(kappa*(kappa*(t81 + (-1225.0/16.0)) + (-315.0/16.0)) + (-525.0/64.0)) + (-175.0/64.0)) + theta*(t45*(kappa*(kappa*(t82 + (-1225.0/16.0)) + (-105.0/8.0)) + (-175.0/64.0)) + theta*(t69*(kappa*(t81 + (-1225.0/32.0)) + (-105.0/32.0)) + theta*(((35.0/4.0))*t185 + t67*(t80 + (-245.0/32.0))))))))
        K_3_3 = -t216*t63*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(-t83 + (-245.0/256.0)) + (-315.0/256.0)) + (-875.0/512.0)) + (-1225.0/512.0)) + (-6615.0/2048.0)) + (-8085.0/2048.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(-t84 + (-1225.0/256.0)) + (-315.0/64.0)) + (-2625.0/512.0)) + (-1225.0/256.0)) + (-6615.0/2048.0)) + theta*(t47*(kappa*(kappa*(kappa*(-t85 + (-1225.0/128.0)) + (-945.0/128.0)) + (-2625.0/512.0)) + (-1225.0/512.0)) + theta*(t45*(kappa*(kappa*(-t86 + (-1225.0/128.0)) + (-315.0/64.0)) + (-875.0/512.0)) + theta*(t69*(kappa*(-t85 + (-1225.0/256.0)) + (-315.0/256.0)) + theta*(-t187 + t67*(-t84 + (-245.0/256.0))))))))
        K_3_4 = -t217*t91*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(-t87 + (-147.0/512.0)) + (-315.0/512.0)) + (-1225.0/1024.0)) + (-2205.0/1024.0)) + (-14553.0/4096.0)) + (-21021.0/4096.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(-t88 + (-735.0/512.0)) + (-315.0/128.0)) + (-3675.0/1024.0)) + (-2205.0/512.0)) + (-14553.0/4096.0)) + theta*(t47*(kappa*(kappa*(kappa*(-t89 + (-735.0/256.0)) + (-945.0/256.0)) + (-3675.0/1024.0)) + (-2205.0/1024.0)) + theta*(t45*(kappa*(kappa*(-t90 + (-735.0/256.0)) + (-315.0/128.0)) + (-1225.0/1024.0)) + theta*(t69*(kappa*(-t89 + (-735.0/512.0)) + (-315.0/512.0)) + theta*(-(7.0/64.0)*t185 + t67*(-t88 + (-147.0/512.0))))))))
        K_4_0 = -t21*t212*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((567.0/4.0) - t53) - 315) + (2205.0/8.0)) + (-945.0/16.0)) + (-315.0/32.0)) + (-63.0/16.0)) + (-135.0/64.0)) + (-315.0/256.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((3969.0/4.0) - t99) - 1890) + (11025.0/8.0)) + (-945.0/4.0)) + (-945.0/32.0)) + (-63.0/8.0)) + (-135.0/64.0)) + theta*(t47*(kappa*(kappa*(kappa*(kappa*(kappa*((11907.0/4.0) - t100) - 4725) + (11025.0/4.0)) + (-2835.0/8.0)) + (-945.0/32.0)) + (-63.0/16.0)) + theta*(t45*(kappa*(kappa*(kappa*(kappa*((19845.0/4.0) - t101) - 6300) + (11025.0/4.0)) + (-945.0/4.0)) + (-315.0/32.0)) + theta*(t69*(kappa*(kappa*(kappa*((19845.0/4.0) - t102) - 4725) + (11025.0/8.0)) + (-945.0/16.0)) + theta*(t67*(kappa*(kappa*((11907.0/4.0) - t101) - 1890) + (2205.0/8.0)) + theta*(t98*(kappa*((3969.0/4.0) - t100) - 315) + theta*(-(45.0/2.0)*t191 + t96*((567.0/4.0) - t99)))))))))
        K_4_1 = -t214*t42*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t103 + (-2835.0/16.0)) + (945.0/4.0)) + (-2205.0/32.0)) + (-945.0/64.0)) + (-945.0/128.0)) + (-315.0/64.0)) + (-945.0/256.0)) + (-2835.0/1024.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t104 + (-19845.0/16.0)) + (2835.0/2.0)) + (-11025.0/32.0)) + (-945.0/16.0)) + (-2835.0/128.0)) + (-315.0/32.0)) + (-945.0/256.0)) + theta*(t47*(kappa*(kappa*(kappa*(kappa*(kappa*(t105 + (-59535.0/16.0)) + (14175.0/4.0)) + (-11025.0/16.0)) + (-2835.0/32.0)) + (-2835.0/128.0)) + (-315.0/64.0)) + theta*(t45*(kappa*(kappa*(kappa*(kappa*(t106 + (-99225.0/16.0)) + 4725) + (-11025.0/16.0)) + (-945.0/16.0)) + (-945.0/128.0)) + theta*(t69*(kappa*(kappa*(kappa*(t107 + (-99225.0/16.0)) + (14175.0/4.0)) + (-11025.0/32.0)) + (-945.0/64.0)) + theta*(t67*(kappa*(kappa*(t106 + (-59535.0/16.0)) + (2835.0/2.0)) + (-2205.0/32.0)) + theta*(t98*(kappa*(t105 + (-19845.0/16.0)) + (945.0/4.0)) + theta*(((315.0/8.0))*t191 + t96*(t104 + (-2835.0/16.0))))))))))
        K_4_2 = -t215*t63*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2835.0/32.0) - t109) + (-315.0/8.0)) + (-735.0/64.0)) + (-945.0/128.0)) + (-1575.0/256.0)) + (-735.0/128.0)) + (-2835.0/512.0)) + (-10395.0/2048.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((19845.0/32.0) - t77) + (-945.0/4.0)) + (-3675.0/64.0)) + (-945.0/32.0)) + (-4725.0/256.0)) + (-735.0/64.0)) + (-2835.0/512.0)) + theta*(t47*(kappa*(kappa*(kappa*(kappa*(kappa*((59535.0/32.0) - t110) + (-4725.0/8.0)) + (-3675.0/32.0)) + (-2835.0/64.0)) + (-4725.0/256.0)) + (-735.0/128.0)) + theta*(t45*(kappa*(kappa*(kappa*(kappa*((99225.0/32.0) - t111) + (-1575.0/2.0)) + (-3675.0/32.0)) + (-945.0/32.0)) + (-1575.0/256.0)) + theta*(t69*(kappa*(kappa*(kappa*((99225.0/32.0) - t112) + (-4725.0/8.0)) + (-3675.0/64.0)) + (-945.0/128.0)) + theta*(t67*(kappa*(kappa*((59535.0/32.0) - t111) + (-945.0/4.0)) + (-735.0/64.0)) + theta*(t98*(kappa*((19845.0/32.0) - t110) + (-315.0/8.0)) + theta*(-(525.0/16.0)*t191 + t96*((2835.0/32.0) - t77)))))))))
        K_4_3 = -t216*t91*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t113 + (-2835.0/256.0)) + (-315.0/64.0)) + (-2205.0/512.0)) + (-4725.0/1024.0)) + (-11025.0/2048.0)) + (-6615.0/1024.0)) + (-31185.0/4096.0)) + (-135135.0/16384.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t114 + (-19845.0/256.0)) + (-945.0/32.0)) + (-11025.0/512.0)) + (-4725.0/256.0)) + (-33075.0/2048.0)) + (-6615.0/512.0)) + (-31185.0/4096.0)) + theta*(t47*(kappa*(kappa*(kappa*(kappa*(kappa*(t115 + (-59535.0/256.0)) + (-4725.0/64.0)) + (-11025.0/256.0)) + (-14175.0/512.0)) + (-33075.0/2048.0)) + (-6615.0/1024.0)) + theta*(t45*(kappa*(kappa*(kappa*(kappa*(t116 + (-99225.0/256.0)) + (-1575.0/16.0)) + (-11025.0/256.0)) + (-4725.0/256.0)) + (-11025.0/2048.0)) + theta*(t69*(kappa*(kappa*(kappa*(t117 + (-99225.0/256.0)) + (-4725.0/64.0)) + (-11025.0/512.0)) + (-4725.0/1024.0)) + theta*(t67*(kappa*(kappa*(t116 + (-59535.0/256.0)) + (-945.0/32.0)) + (-2205.0/512.0)) + theta*(t98*(kappa*(t115 + (-19845.0/256.0)) + (-315.0/64.0)) + theta*(((1575.0/128.0))*t191 + t96*(t114 + (-2835.0/256.0))))))))))
        K_4_4 = -t123*t217*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(-t118 + (-567.0/512.0)) + (-189.0/128.0)) + (-2205.0/1024.0)) + (-6615.0/2048.0)) + (-19845.0/4096.0)) + (-14553.0/2048.0)) + (-81081.0/8192.0)) + (-405405.0/32768.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(-t119 + (-3969.0/512.0)) + (-567.0/64.0)) + (-11025.0/1024.0)) + (-6615.0/512.0)) + (-59535.0/4096.0)) + (-14553.0/1024.0)) + (-81081.0/8192.0)) + theta*(t47*(kappa*(kappa*(kappa*(kappa*(kappa*(-t120 + (-11907.0/512.0)) + (-2835.0/128.0)) + (-11025.0/512.0)) + (-19845.0/1024.0)) + (-59535.0/4096.0)) + (-14553.0/2048.0)) + theta*(t45*(kappa*(kappa*(kappa*(kappa*(-t121 + (-19845.0/512.0)) + (-945.0/32.0)) + (-11025.0/512.0)) + (-6615.0/512.0)) + (-19845.0/4096.0)) + theta*(t69*(kappa*(kappa*(kappa*(-t122 + (-19845.0/512.0)) + (-2835.0/128.0)) + (-11025.0/1024.0)) + (-6615.0/2048.0)) + theta*(t67*(kappa*(kappa*(-t121 + (-11907.0/512.0)) + (-567.0/64.0)) + (-2205.0/1024.0)) + theta*(t98*(kappa*(-t120 + (-3969.0/512.0)) + (-189.0/128.0)) + theta*(-t193 + t96*(-t119 + (-567.0/512.0))))))))))
        K_5_0 = -t212*t42*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t129 + (-1089.0/4.0)) + (3465.0/4.0)) + (-10395.0/8.0)) + (3465.0/4.0)) + (-4851.0/32.0)) + (-693.0/32.0)) + (-495.0/64.0)) + (-495.0/128.0)) + (-1155.0/512.0)) + (-693.0/512.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t130 + (-9801.0/4.0)) + 6930) + (-72765.0/8.0)) + (10395.0/2.0)) + (-24255.0/32.0)) + (-693.0/8.0)) + (-1485.0/64.0)) + (-495.0/64.0)) + (-1155.0/512.0)) + theta*(t47*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t131 - 9801) + 24255) + (-218295.0/8.0)) + (51975.0/4.0)) + (-24255.0/16.0)) + (-2079.0/16.0)) + (-1485.0/64.0)) + (-495.0/128.0)) + theta*(t45*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t132 - 22869) + 48510) + (-363825.0/8.0)) + 17325) + (-24255.0/16.0)) + (-693.0/8.0)) + (-495.0/64.0)) + theta*(t69*(kappa*(kappa*(kappa*(kappa*(kappa*(t133 + (-68607.0/2.0)) + (121275.0/2.0)) + (-363825.0/8.0)) + (51975.0/4.0)) + (-24255.0/32.0)) + (-693.0/32.0)) + theta*(t67*(kappa*(kappa*(kappa*(kappa*(t134 + (-68607.0/2.0)) + 48510) + (-218295.0/8.0)) + (10395.0/2.0)) + (-4851.0/32.0)) + theta*(t98*(kappa*(kappa*(kappa*(t133 - 22869) + 24255) + (-72765.0/8.0)) + (3465.0/4.0)) + theta*(t96*(kappa*(kappa*(t132 - 9801) + 6930) + (-10395.0/8.0)) + theta*(t128*(kappa*(t131 + (-9801.0/4.0)) + (3465.0/4.0)) + theta*(t127*(t130 + (-1089.0/4.0)) + 33*t198))))))))))
        K_5_1 = -t214*t63*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((7623.0/16.0) - t135) + (-17325.0/16.0)) + (31185.0/32.0)) + (-3465.0/16.0)) + (-4851.0/128.0)) + (-2079.0/128.0)) + (-2475.0/256.0)) + (-3465.0/512.0)) + (-10395.0/2048.0)) + (-7623.0/2048.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((68607.0/16.0) - t136) + (-17325.0/2.0)) + (218295.0/32.0)) + (-10395.0/8.0)) + (-24255.0/128.0)) + (-2079.0/32.0)) + (-7425.0/256.0)) + (-3465.0/256.0)) + (-10395.0/2048.0)) + theta*(t47*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((68607.0/4.0) - t137) + (-121275.0/4.0)) + (654885.0/32.0)) + (-51975.0/16.0)) + (-24255.0/64.0)) + (-6237.0/64.0)) + (-7425.0/256.0)) + (-3465.0/512.0)) + theta*(t45*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((160083.0/4.0) - t138) + (-121275.0/2.0)) + (1091475.0/32.0)) + (-17325.0/4.0)) + (-24255.0/64.0)) + (-2079.0/32.0)) + (-2475.0/256.0)) + theta*(t69*(kappa*(kappa*(kappa*(kappa*(kappa*((480249.0/8.0) - t139) + (-606375.0/8.0)) + (1091475.0/32.0)) + (-51975.0/16.0)) + (-24255.0/128.0)) + (-2079.0/128.0)) + theta*(t67*(kappa*(kappa*(kappa*(kappa*((480249.0/8.0) - t140) + (-121275.0/2.0)) + (654885.0/32.0)) + (-10395.0/8.0)) + (-4851.0/128.0)) + theta*(t98*(kappa*(kappa*(kappa*((160083.0/4.0) - t139) + (-121275.0/4.0)) + (218295.0/32.0)) + (-3465.0/16.0)) + theta*(t96*(kappa*(kappa*((68607.0/4.0) - t138) + (-17325.0/2.0)) + (31185.0/32.0)) + theta*(t128*(kappa*((68607.0/16.0) - t137) + (-17325.0/16.0)) + theta*(t127*((7623.0/16.0) - t136) - (297.0/4.0)*t198))))))))))
        K_5_2 = -t215*t91*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t141 + (-12705.0/32.0)) + (17325.0/32.0)) + (-10395.0/64.0)) + (-1155.0/32.0)) + (-4851.0/256.0)) + (-3465.0/256.0)) + (-5775.0/512.0)) + (-10395.0/1024.0)) + (-38115.0/4096.0)) + (-33033.0/4096.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t142 + (-114345.0/32.0)) + (17325.0/4.0)) + (-72765.0/64.0)) + (-3465.0/16.0)) + (-24255.0/256.0)) + (-3465.0/64.0)) + (-17325.0/512.0)) + (-10395.0/512.0)) + (-38115.0/4096.0)) + theta*(t47*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t143 + (-114345.0/8.0)) + (121275.0/8.0)) + (-218295.0/64.0)) + (-17325.0/32.0)) + (-24255.0/128.0)) + (-10395.0/128.0)) + (-17325.0/512.0)) + (-10395.0/1024.0)) + theta*(t45*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t144 + (-266805.0/8.0)) + (121275.0/4.0)) + (-363825.0/64.0)) + (-5775.0/8.0)) + (-24255.0/128.0)) + (-3465.0/64.0)) + (-5775.0/512.0)) + theta*(t69*(kappa*(kappa*(kappa*(kappa*(kappa*(t145 + (-800415.0/16.0)) + (606375.0/16.0)) + (-363825.0/64.0)) + (-17325.0/32.0)) + (-24255.0/256.0)) + (-3465.0/256.0)) + theta*(t67*(kappa*(kappa*(kappa*(kappa*(t146 + (-800415.0/16.0)) + (121275.0/4.0)) + (-218295.0/64.0)) + (-3465.0/16.0)) + (-4851.0/256.0)) + theta*(t98*(kappa*(kappa*(kappa*(t145 + (-266805.0/8.0)) + (121275.0/8.0)) + (-72765.0/64.0)) + (-1155.0/32.0)) + theta*(t96*(kappa*(kappa*(t144 + (-114345.0/8.0)) + (17325.0/4.0)) + (-10395.0/64.0)) + theta*(t128*(kappa*(t143 + (-114345.0/32.0)) + (17325.0/32.0)) + theta*(t127*(t142 + (-12705.0/32.0)) + ((693.0/8.0))*t198))))))))))
        K_5_3 = -t123*t216*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((38115.0/256.0) - t148) + (-17325.0/256.0)) + (-10395.0/512.0)) + (-3465.0/256.0)) + (-24255.0/2048.0)) + (-24255.0/2048.0)) + (-51975.0/4096.0)) + (-114345.0/8192.0)) + (-495495.0/32768.0)) + (-495495.0/32768.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((343035.0/256.0) - t149) + (-17325.0/32.0)) + (-72765.0/512.0)) + (-10395.0/128.0)) + (-121275.0/2048.0)) + (-24255.0/512.0)) + (-155925.0/4096.0)) + (-114345.0/4096.0)) + (-495495.0/32768.0)) + theta*(t47*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((343035.0/64.0) - t150) + (-121275.0/64.0)) + (-218295.0/512.0)) + (-51975.0/256.0)) + (-121275.0/1024.0)) + (-72765.0/1024.0)) + (-155925.0/4096.0)) + (-114345.0/8192.0)) + theta*(t45*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((800415.0/64.0) - t151) + (-121275.0/32.0)) + (-363825.0/512.0)) + (-17325.0/64.0)) + (-121275.0/1024.0)) + (-24255.0/512.0)) + (-51975.0/4096.0)) + theta*(t69*(kappa*(kappa*(kappa*(kappa*(kappa*((2401245.0/128.0) - t152) + (-606375.0/128.0)) + (-363825.0/512.0)) + (-51975.0/256.0)) + (-121275.0/2048.0)) + (-24255.0/2048.0)) + theta*(t67*(kappa*(kappa*(kappa*(kappa*((2401245.0/128.0) - t153) + (-121275.0/32.0)) + (-218295.0/512.0)) + (-10395.0/128.0)) + (-24255.0/2048.0)) + theta*(t98*(kappa*(kappa*(kappa*((800415.0/64.0) - t152) + (-121275.0/64.0)) + (-72765.0/512.0)) + (-3465.0/256.0)) + theta*(t96*(kappa*(kappa*((343035.0/64.0) - t151) + (-17325.0/32.0)) + (-10395.0/512.0)) + theta*(t128*(kappa*((343035.0/256.0) - t150) + (-17325.0/256.0)) + theta*(t127*((38115.0/256.0) - t149) - (3465.0/64.0)*t198))))))))))
        K_5_4 = -t154*t217*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t155 + (-7623.0/512.0)) + (-3465.0/512.0)) + (-6237.0/1024.0)) + (-3465.0/512.0)) + (-33957.0/4096.0)) + (-43659.0/4096.0)) + (-114345.0/8192.0)) + (-297297.0/16384.0)) + (-1486485.0/65536.0)) + (-1684683.0/65536.0)) + theta*(t25*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t156 + (-68607.0/512.0)) + (-3465.0/64.0)) + (-43659.0/1024.0)) + (-10395.0/256.0)) + (-169785.0/4096.0)) + (-43659.0/1024.0)) + (-343035.0/8192.0)) + (-297297.0/8192.0)) + (-1486485.0/65536.0)) + theta*(t47*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t157 + (-68607.0/128.0)) + (-24255.0/128.0)) + (-130977.0/1024.0)) + (-51975.0/512.0)) + (-169785.0/2048.0)) + (-130977.0/2048.0)) + (-343035.0/8192.0)) + (-297297.0/16384.0)) + theta*(t45*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t158 + (-160083.0/128.0)) + (-24255.0/64.0)) + (-218295.0/1024.0)) + (-17325.0/128.0)) + (-169785.0/2048.0)) + (-43659.0/1024.0)) + (-114345.0/8192.0)) + theta*(t69*(kappa*(kappa*(kappa*(kappa*(kappa*(t159 + (-480249.0/256.0)) + (-121275.0/256.0)) + (-218295.0/1024.0)) + (-51975.0/512.0)) + (-169785.0/4096.0)) + (-43659.0/4096.0)) + theta*(t67*(kappa*(kappa*(kappa*(kappa*(t160 + (-480249.0/256.0)) + (-24255.0/64.0)) + (-130977.0/1024.0)) + (-10395.0/256.0)) + (-33957.0/4096.0)) + theta*(t98*(kappa*(kappa*(kappa*(t159 + (-160083.0/128.0)) + (-24255.0/128.0)) + (-43659.0/1024.0)) + (-3465.0/512.0)) + theta*(t96*(kappa*(kappa*(t158 + (-68607.0/128.0)) + (-3465.0/64.0)) + (-6237.0/1024.0)) + theta*(t128*(kappa*(t157 + (-68607.0/512.0)) + (-3465.0/512.0)) + theta*(t127*(t156 + (-7623.0/512.0)) + ((2079.0/128.0))*t198))))))))))
        G_0_0 = -t222*(t220*(t219*((63.0/2.0) - t218) + (-161.0/4.0)) + t220*(t219*(t218 + (3.0/2.0)) + (-3.0/4.0)))
        G_0_1 = -t222*(t224*(t219*(-t223 + (-21.0/8.0)) + (-9.0/16.0)) + t224*(t219*(t223 + (-81.0/8.0)) + (277.0/16.0)))
        G_0_2 = -t222*(t226*(t219*(-t225 + (-13.0/16.0)) + (-15.0/32.0)) + t226*(t219*(t225 + (-33.0/16.0)) + (139.0/32.0)))
        G_0_3 = -t222*(t228*(t219*(-t227 + (-57.0/128.0)) + (-105.0/256.0)) + t228*(t219*(t227 + (-117.0/128.0)) + (581.0/256.0)))
        G_0_4 = -t222*(t230*(t219*(-t229 + (-75.0/256.0)) + (-189.0/512.0)) + t230*(t219*(t229 + (-135.0/256.0)) + (769.0/512.0)))
        G_1_0 = -t222*(t224*(t219*(t219*(t219*(90 - t231) - 30) + (-15.0/4.0)) + (-15.0/16.0)) + t224*(t219*(t219*(t219*(t231 - 430) + 774) + (-2363.0/4.0)) + (3127.0/16.0))) - t48
        G_1_1 = -t222*(t226*(t219*(t219*(t219*((795.0/2.0) - t232) + (-1797.0/2.0)) + (15447.0/16.0)) + (-35229.0/64.0)) + t226*(t219*(t219*(t219*(t232 + (15.0/2.0)) + (-15.0/2.0)) + (-45.0/16.0)) + (-75.0/64.0)))
        G_1_2 = -t222*(t228*(t219*(t219*(t219*(-t233 + (-55.0/4.0)) + (-15.0/4.0)) + (-75.0/32.0)) + (-175.0/128.0)) + t228*(t219*(t219*(t219*(t233 + (-315.0/4.0)) + (851.0/4.0)) + (-9303.0/32.0)) + (29367.0/128.0)))
        G_1_3 = -t222*(t230*(t219*(t219*(t219*(-t234 + (-105.0/32.0)) + (-75.0/32.0)) + (-525.0/256.0)) + (-1575.0/1024.0)) + t230*(t219*(t219*(t219*(t234 + (-365.0/32.0)) + (1143.0/32.0)) + (-15065.0/256.0)) + (59903.0/1024.0)))
        G_1_4 = -t222*(t236*(t219*(t219*(t219*(-t235 + (-93.0/64.0)) + (-105.0/64.0)) + (-945.0/512.0)) + (-3465.0/2048.0)) + t236*(t219*(t219*(t219*(t235 + (-249.0/64.0)) + (885.0/64.0)) + (-13605.0/512.0)) + (64737.0/2048.0)))
        G_2_0 = -t222*(t226*(t219*(t219*(t219*(t219*(t219*(4088 - t237) - 9372) + 10033) + (-11397.0/2.0)) + (23997.0/16.0)) + (-3193.0/32.0)) + t226*(t219*(t219*(t219*(t219*(t219*(t237 - 1512) + 1260) - 175) + (-35.0/2.0)) + (-63.0/16.0)) + (-35.0/32.0)))
        G_2_1 = -t222*(t228*(t219*(t219*(t219*(t219*(t219*(910 - t238) - 315) + (-175.0/4.0)) + (-105.0/8.0)) + (-315.0/64.0)) + (-245.0/128.0)) + t228*(t219*(t219*(t219*(t219*(t219*(t238 - 6090) + 16815) + (-93455.0/4.0)) + (151937.0/8.0)) + (-566823.0/64.0)) + (259001.0/128.0))) - t74
        G_2_2 = -t222*(t230*(t219*(t219*(t219*(t219*(t219*(3535 - t239) + (-22755.0/2.0)) + (154545.0/8.0)) + (-323961.0/16.0)) + (1705293.0/128.0)) + (-1330909.0/256.0)) + t230*(t219*(t219*(t219*(t219*(t219*(t239 + 35) + (-105.0/2.0)) + (-175.0/8.0)) + (-175.0/16.0)) + (-735.0/128.0)) + (-735.0/256.0)))
        G_2_3 = -t222*(t236*(t219*(t219*(t219*(t219*(t219*(-t240 + (-525.0/8.0)) + (-315.0/16.0)) + (-875.0/64.0)) + (-1225.0/128.0)) + (-6615.0/1024.0)) + (-8085.0/2048.0)) + t236*(t219*(t219*(t219*(t219*(t219*(t240 + (-4025.0/8.0)) + (29535.0/16.0)) + (-236235.0/64.0)) + (602817.0/128.0)) + (-4050819.0/1024.0)) + (4377865.0/2048.0)))
        G_2_4 = -t222*(t242*(t219*(t219*(t219*(t219*(t219*(-t241 + (-203.0/16.0)) + (-315.0/32.0)) + (-1225.0/128.0)) + (-2205.0/256.0)) + (-14553.0/2048.0)) + (-21021.0/4096.0)) + t242*(t219*(t219*(t219*(t219*(t219*(t241 + (-903.0/16.0)) + (7431.0/32.0)) + (-68265.0/128.0)) + (204549.0/256.0)) + (-1661013.0/2048.0)) + (2262425.0/4096.0)))
        G_3_0 = -t222*(t228*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(15264 - t243) - 20160) + 8820) - 945) + (-315.0/4.0)) + (-63.0/4.0)) + (-135.0/32.0)) + (-315.0/256.0)) + t228*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t243 - 31968) + 89024) - 123740) + 99753) + (-181435.0/4.0)) + (40171.0/4.0)) + (-19299.0/32.0)) + (-7285.0/256.0)))
        G_3_1 = -t222*(t230*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(65016 - t244) - 211792) + 362383) + (-1524135.0/4.0)) + (3985103.0/16.0)) + (-1540769.0/16.0)) + (2394195.0/128.0)) + (-1007485.0/1024.0)) + t230*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t244 - 17640) + 15120) - 2205) + (-945.0/4.0)) + (-945.0/16.0)) + (-315.0/16.0)) + (-945.0/128.0)) + (-2835.0/1024.0)))
        G_3_2 = -t108 - t222*(t236*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(7140 - t245) - 2520) + (-735.0/2.0)) + (-945.0/8.0)) + (-1575.0/32.0)) + (-735.0/32.0)) + (-2835.0/256.0)) + (-10395.0/2048.0)) + t236*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t245 - 61740) + 229880) + (-931315.0/2.0)) + (4809545.0/8.0)) + (-16315815.0/32.0)) + (8985211.0/32.0)) + (-24262159.0/256.0)) + (33910187.0/2048.0)))
        G_3_3 = -t222*(t242*(t219*(t219*(t219*(t219*(t219*(t219*(t219*((51975.0/2.0) - t246) - 108745) + (4064095.0/16.0)) + (-24808995.0/64.0)) + (102991215.0/256.0)) + (-73147077.0/256.0)) + (278488803.0/2048.0)) + (-661676849.0/16384.0)) + t242*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t246 + (315.0/2.0)) - 315) + (-2205.0/16.0)) + (-4725.0/64.0)) + (-11025.0/256.0)) + (-6615.0/256.0)) + (-31185.0/2048.0)) + (-135135.0/16384.0)))
        G_3_4 = -t222*(t248*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(-t247 + (-1197.0/4.0)) + (-189.0/2.0)) + (-2205.0/32.0)) + (-6615.0/128.0)) + (-19845.0/512.0)) + (-14553.0/512.0)) + (-81081.0/4096.0)) + (-405405.0/32768.0)) + t248*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t247 + (-11529.0/4.0)) + (26761.0/2.0)) + (-1131529.0/32.0)) + (7955295.0/128.0)) + (-38940165.0/512.0)) + (33696429.0/512.0)) + (-164024061.0/4096.0)) + (540088397.0/32768.0)))
        G_4_0 = -t222*(t230*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(221056 - t249) - 724800) + 1242320) - 1301264) + 842065) + (-640927.0/2.0)) + (491825.0/8.0)) + (-106465.0/32.0)) + (-38663.0/256.0)) + (-8471.0/512.0)) + t230*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t249 - 122496) + 221760) - 166320) + 55440) - 4851) + (-693.0/2.0)) + (-495.0/8.0)) + (-495.0/32.0)) + (-1155.0/256.0)) + (-693.0/512.0)))
        G_4_1 = -t222*(t236*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(205920 - t250) - 277200) + 124740) - 13860) + (-4851.0/4.0)) + (-2079.0/8.0)) + (-2475.0/32.0)) + (-3465.0/128.0)) + (-10395.0/1024.0)) + (-7623.0/2048.0)) + t236*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t250 - 567072) + 2129040) - 4334940) + 5603844) + (-18945111.0/4.0)) + (20679579.0/8.0)) + (-27400395.0/32.0)) + (18698745.0/128.0)) + (-7252983.0/1024.0)) + (-575445.0/2048.0)))
        G_4_2 = -t222*(t242*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(742896 - t251) - 3139080) + 7389018) - 11336010) + (94356577.0/8.0)) + (-133967595.0/16.0)) + (253330449.0/64.0)) + (-297886261.0/256.0)) + (367085769.0/2048.0)) + (-31925475.0/4096.0)) + t242*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t251 - 158928) + 138600) - 20790) - 2310) + (-4851.0/8.0)) + (-3465.0/16.0)) + (-5775.0/64.0)) + (-10395.0/256.0)) + (-38115.0/2048.0)) + (-33033.0/4096.0)))
        G_4_3 = -t147 - t222*(t248*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(48510 - t252) - 17325) + (-10395.0/4.0)) + (-3465.0/4.0)) + (-24255.0/64.0)) + (-24255.0/128.0)) + (-51975.0/512.0)) + (-114345.0/2048.0)) + (-495495.0/16384.0)) + (-495495.0/32768.0)) + t248*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t252 - 515130) + 2417625) + (-25805955.0/4.0)) + (45742305.0/4.0)) + (-902301155.0/64.0)) + (1572850315.0/128.0)) + (-3853558055.0/512.0)) + (6432370905.0/2048.0)) + (-13634523875.0/16384.0)) + (3858809435.0/32768.0)))
        G_4_4 = -t222*(t254*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(169785 - t253) + (-1751715.0/2.0)) + (20886075.0/8.0)) + (-41949327.0/8.0)) + (954960279.0/128.0)) + (-1968652929.0/256.0)) + (5903667255.0/1024.0)) + (-12706282335.0/4096.0)) + (37941380079.0/32768.0)) + (-18198586761.0/65536.0)) + t254*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t219*(t253 + 693) + (-3465.0/2.0)) + (-6237.0/8.0)) + (-3465.0/8.0)) + (-33957.0/128.0)) + (-43659.0/256.0)) + (-114345.0/1024.0)) + (-297297.0/4096.0)) + (-1486485.0/32768.0)) + (-1684683.0/65536.0)))
        gA_0 = t170*(2*math.pi*chi*t219*t256 - t219*t255*((3.0/8.0) - (9.0/8.0)*alpha)) + (15.0/4.0)
        gA_1 = t170*(t257*t259 - t259*(t219*(t219*(((15.0/8.0))*alpha + (15.0/8.0)) + (-15.0/2.0)) + (15.0/4.0)))
        gA_2 = t170*(2*math.pi*chi*t261*t262 - t255*t261*(t219*(t258*((175.0/8.0) - t260) + (-175.0/8.0)) + (35.0/4.0)))
        gA_3 = t170*(t264*t265 - t264*(t219*(t258*(t219*(((945.0/32.0))*alpha + (-4725.0/32.0)) + (315.0/2.0)) + (-945.0/16.0)) + (315.0/16.0)))
        gA_4 = t170*(t267*t268 - t267*(t219*(t258*(t219*(t219*((20097.0/32.0) - (693.0/8.0)*alpha) + (-17325.0/16.0)) + (10395.0/16.0)) + (-4851.0/32.0)) + (693.0/16.0)))
        gB_0 = t219*t256*t269
        gB_1 = t257*t258*t269
        gB_2 = t261*t262*t269
        gB_3 = t263*t265*t269
        gB_4 = t266*t268*t269
        gp0 = 1.0/G_0_0
        gf1_0 = G_1_0*gp0
        ga1_1_0 = G_1_1 - gf1_0*G_0_1
        ga1_2_0 = G_1_2 - gf1_0*G_0_2
        ga1_3_0 = G_1_3 - gf1_0*G_0_3
        ga1_4_0 = G_1_4 - gf1_0*G_0_4
        gb0_1_0 = gA_1 - gf1_0*gA_0
        gb1_1_0 = gB_1 - gf1_0*gB_0
        gf2_0 = G_2_0*gp0
        ga2_1_0 = G_2_1 - gf2_0*G_0_1
        ga2_2_0 = G_2_2 - gf2_0*G_0_2
        ga2_3_0 = G_2_3 - gf2_0*G_0_3
        ga2_4_0 = G_2_4 - gf2_0*G_0_4
        gb0_2_0 = gA_2 - gf2_0*gA_0
        gb1_2_0 = gB_2 - gf2_0*gB_0
        gf3_0 = G_3_0*gp0
        ga3_1_0 = G_3_1 - gf3_0*G_0_1
        ga3_2_0 = G_3_2 - gf3_0*G_0_2
        ga3_3_0 = G_3_3 - gf3_0*G_0_3
        ga3_4_0 = G_3_4 - gf3_0*G_0_4
        gb0_3_0 = gA_3 - gf3_0*gA_0
        gb1_3_0 = gB_3 - gf3_0*gB_0
        gf4_0 = G_4_0*gp0
        ga4_1_0 = G_4_1 - gf4_0*G_0_1
        ga4_2_0 = G_4_2 - gf4_0*G_0_2
        ga4_3_0 = G_4_3 - gf4_0*G_0_3
        ga4_4_0 = G_4_4 - gf4_0*G_0_4
        gb0_4_0 = gA_4 - gf4_0*gA_0
        gb1_4_0 = gB_4 - gf4_0*gB_0
        gp1 = 1.0/ga1_1_0
        gf2_1 = ga2_1_0*gp1
        ga2_2_1 = ga2_2_0 - gf2_1*ga1_2_0
        ga2_3_1 = ga2_3_0 - gf2_1*ga1_3_0
        ga2_4_1 = ga2_4_0 - gf2_1*ga1_4_0
        gb0_2_1 = gb0_2_0 - gf2_1*gb0_1_0
        gb1_2_1 = gb1_2_0 - gf2_1*gb1_1_0
        gf3_1 = ga3_1_0*gp1
        ga3_2_1 = ga3_2_0 - gf3_1*ga1_2_0
        ga3_3_1 = ga3_3_0 - gf3_1*ga1_3_0
        ga3_4_1 = ga3_4_0 - gf3_1*ga1_4_0
        gb0_3_1 = gb0_3_0 - gf3_1*gb0_1_0
        gb1_3_1 = gb1_3_0 - gf3_1*gb1_1_0
        gf4_1 = ga4_1_0*gp1
        ga4_2_1 = ga4_2_0 - gf4_1*ga1_2_0
        ga4_3_1 = ga4_3_0 - gf4_1*ga1_3_0
        ga4_4_1 = ga4_4_0 - gf4_1*ga1_4_0
        gb0_4_1 = gb0_4_0 - gf4_1*gb0_1_0
        gb1_4_1 = gb1_4_0 - gf4_1*gb1_1_0
        gp2 = 1.0/ga2_2_1
        gf3_2 = ga3_2_1*gp2
        ga3_3_2 = ga3_3_1 - gf3_2*ga2_3_1
        ga3_4_2 = ga3_4_1 - gf3_2*ga2_4_1
        gb0_3_2 = gb0_3_1 - gf3_2*gb0_2_1
        gb1_3_2 = gb1_3_1 - gf3_2*gb1_2_1
        gf4_2 = ga4_2_1*gp2
        ga4_3_2 = ga4_3_1 - gf4_2*ga2_3_1
        ga4_4_2 = ga4_4_1 - gf4_2*ga2_4_1
        gb0_4_2 = gb0_4_1 - gf4_2*gb0_2_1
        gb1_4_2 = gb1_4_1 - gf4_2*gb1_2_1
        gp3 = 1.0/ga3_3_2
        gf4_3 = ga4_3_2*gp3
        ga4_4_3 = ga4_4_2 - gf4_3*ga3_4_2
        gb0_4_3 = gb0_4_2 - gf4_3*gb0_3_2
        gb1_4_3 = gb1_4_2 - gf4_3*gb1_3_2
        gp4 = 1.0/ga4_4_3
        gx0_4 = gb0_4_3*gp4
        gx1_4 = gb1_4_3*gp4
        gx0_3 = (gb0_3_2 - ga3_4_2*gx0_4)*gp3
        gx1_3 = (gb1_3_2 - ga3_4_2*gx1_4)*gp3
        gx0_2 = (gb0_2_1 - ga2_3_1*gx0_3 - ga2_4_1*gx0_4)*gp2
        gx1_2 = (gb1_2_1 - ga2_3_1*gx1_3 - ga2_4_1*gx1_4)*gp2
        gx0_1 = (gb0_1_0 - ga1_2_0*gx0_2 - ga1_3_0*gx0_3 - ga1_4_0*gx0_4)*gp1
        gx1_1 = (gb1_1_0 - ga1_2_0*gx1_2 - ga1_3_0*gx1_3 - ga1_4_0*gx1_4)*gp1
        gx0_0 = (gA_0 - G_0_1*gx0_1 - G_0_2*gx0_2 - G_0_3*gx0_3 - G_0_4*gx0_4)*gp0
        gx1_0 = (gB_0 - G_0_1*gx1_1 - G_0_2*gx1_2 - G_0_3*gx1_3 - G_0_4*gx1_4)*gp0
        rA_0 = sA_0 - K_0_0*gx0_0 - K_0_1*gx0_1 - K_0_2*gx0_2 - K_0_3*gx0_3 - K_0_4*gx0_4
        rA_1 = sA_1 - K_1_0*gx0_0 - K_1_1*gx0_1 - K_1_2*gx0_2 - K_1_3*gx0_3 - K_1_4*gx0_4
        rA_2 = sA_2 - K_2_0*gx0_0 - K_2_1*gx0_1 - K_2_2*gx0_2 - K_2_3*gx0_3 - K_2_4*gx0_4
        rA_3 = sA_3 - K_3_0*gx0_0 - K_3_1*gx0_1 - K_3_2*gx0_2 - K_3_3*gx0_3 - K_3_4*gx0_4
        rA_4 = sA_4 - K_4_0*gx0_0 - K_4_1*gx0_1 - K_4_2*gx0_2 - K_4_3*gx0_3 - K_4_4*gx0_4
        rA_5 = sA_5 - K_5_0*gx0_0 - K_5_1*gx0_1 - K_5_2*gx0_2 - K_5_3*gx0_3 - K_5_4*gx0_4
        rC_0 = sC_0 - K_0_0*gx1_0 - K_0_1*gx1_1 - K_0_2*gx1_2 - K_0_3*gx1_3 - K_0_4*gx1_4
        rC_1 = sC_1 - K_1_0*gx1_0 - K_1_1*gx1_1 - K_1_2*gx1_2 - K_1_3*gx1_3 - K_1_4*gx1_4
        rC_2 = sC_2 - K_2_0*gx1_0 - K_2_1*gx1_1 - K_2_2*gx1_2 - K_2_3*gx1_3 - K_2_4*gx1_4
        rC_3 = sC_3 - K_3_0*gx1_0 - K_3_1*gx1_1 - K_3_2*gx1_2 - K_3_3*gx1_3 - K_3_4*gx1_4
        rC_4 = sC_4 - K_4_0*gx1_0 - K_4_1*gx1_1 - K_4_2*gx1_2 - K_4_3*gx1_3 - K_4_4*gx1_4
        rC_5 = sC_5 - K_5_0*gx1_0 - K_5_1*gx1_1 - K_5_2*gx1_2 - K_5_3*gx1_3 - K_5_4*gx1_4
        ap0 = 1.0/A_0_0
        af1_0 = A_1_0*ap0
        aa1_1_0 = A_1_1 - af1_0*A_0_1
        aa1_2_0 = A_1_2 - af1_0*A_0_2
        aa1_3_0 = A_1_3 - af1_0*A_0_3
        aa1_4_0 = A_1_4 - af1_0*A_0_4
        aa1_5_0 = A_1_5 - af1_0*A_0_5
        ab0_1_0 = sB_1 - af1_0*sB_0
        ab1_1_0 = rA_1 - af1_0*rA_0
        ab2_1_0 = rC_1 - af1_0*rC_0
        af2_0 = A_2_0*ap0
        aa2_1_0 = A_2_1 - af2_0*A_0_1
        aa2_2_0 = A_2_2 - af2_0*A_0_2
        aa2_3_0 = A_2_3 - af2_0*A_0_3
        aa2_4_0 = A_2_4 - af2_0*A_0_4
        aa2_5_0 = A_2_5 - af2_0*A_0_5
        ab0_2_0 = sB_2 - af2_0*sB_0
        ab1_2_0 = rA_2 - af2_0*rA_0
        ab2_2_0 = rC_2 - af2_0*rC_0
        af3_0 = A_3_0*ap0
        aa3_1_0 = A_3_1 - af3_0*A_0_1
        aa3_2_0 = A_3_2 - af3_0*A_0_2
        aa3_3_0 = A_3_3 - af3_0*A_0_3
        aa3_4_0 = A_3_4 - af3_0*A_0_4
        aa3_5_0 = A_3_5 - af3_0*A_0_5
        ab0_3_0 = sB_3 - af3_0*sB_0
        ab1_3_0 = rA_3 - af3_0*rA_0
        ab2_3_0 = rC_3 - af3_0*rC_0
        af4_0 = A_4_0*ap0
        aa4_1_0 = A_4_1 - af4_0*A_0_1
        aa4_2_0 = A_4_2 - af4_0*A_0_2
        aa4_3_0 = A_4_3 - af4_0*A_0_3
        aa4_4_0 = A_4_4 - af4_0*A_0_4
        aa4_5_0 = A_4_5 - af4_0*A_0_5
        ab0_4_0 = sB_4 - af4_0*sB_0
        ab1_4_0 = rA_4 - af4_0*rA_0
        ab2_4_0 = rC_4 - af4_0*rC_0
        af5_0 = A_5_0*ap0
        aa5_1_0 = A_5_1 - af5_0*A_0_1
        aa5_2_0 = A_5_2 - af5_0*A_0_2
        aa5_3_0 = A_5_3 - af5_0*A_0_3
        aa5_4_0 = A_5_4 - af5_0*A_0_4
        aa5_5_0 = A_5_5 - af5_0*A_0_5
        ab0_5_0 = sB_5 - af5_0*sB_0
        ab1_5_0 = rA_5 - af5_0*rA_0
        ab2_5_0 = rC_5 - af5_0*rC_0
        ap1 = 1.0/aa1_1_0
        af2_1 = aa2_1_0*ap1
        aa2_2_1 = aa2_2_0 - af2_1*aa1_2_0
        aa2_3_1 = aa2_3_0 - af2_1*aa1_3_0
        aa2_4_1 = aa2_4_0 - af2_1*aa1_4_0
        aa2_5_1 = aa2_5_0 - af2_1*aa1_5_0
        ab0_2_1 = ab0_2_0 - af2_1*ab0_1_0
        ab1_2_1 = ab1_2_0 - af2_1*ab1_1_0
        ab2_2_1 = ab2_2_0 - af2_1*ab2_1_0
        af3_1 = aa3_1_0*ap1
        aa3_2_1 = aa3_2_0 - af3_1*aa1_2_0
        aa3_3_1 = aa3_3_0 - af3_1*aa1_3_0
        aa3_4_1 = aa3_4_0 - af3_1*aa1_4_0
        aa3_5_1 = aa3_5_0 - af3_1*aa1_5_0
        ab0_3_1 = ab0_3_0 - af3_1*ab0_1_0
        ab1_3_1 = ab1_3_0 - af3_1*ab1_1_0
        ab2_3_1 = ab2_3_0 - af3_1*ab2_1_0
        af4_1 = aa4_1_0*ap1
        aa4_2_1 = aa4_2_0 - af4_1*aa1_2_0
        aa4_3_1 = aa4_3_0 - af4_1*aa1_3_0
        aa4_4_1 = aa4_4_0 - af4_1*aa1_4_0
        aa4_5_1 = aa4_5_0 - af4_1*aa1_5_0
        ab0_4_1 = ab0_4_0 - af4_1*ab0_1_0
        ab1_4_1 = ab1_4_0 - af4_1*ab1_1_0
        ab2_4_1 = ab2_4_0 - af4_1*ab2_1_0
        af5_1 = aa5_1_0*ap1
        aa5_2_1 = aa5_2_0 - af5_1*aa1_2_0
        aa5_3_1 = aa5_3_0 - af5_1*aa1_3_0
        aa5_4_1 = aa5_4_0 - af5_1*aa1_4_0
        aa5_5_1 = aa5_5_0 - af5_1*aa1_5_0
        ab0_5_1 = ab0_5_0 - af5_1*ab0_1_0
        ab1_5_1 = ab1_5_0 - af5_1*ab1_1_0
        ab2_5_1 = ab2_5_0 - af5_1*ab2_1_0
        ap2 = 1.0/aa2_2_1
        af3_2 = aa3_2_1*ap2
        aa3_3_2 = aa3_3_1 - af3_2*aa2_3_1
        aa3_4_2 = aa3_4_1 - af3_2*aa2_4_1
        aa3_5_2 = aa3_5_1 - af3_2*aa2_5_1
        ab0_3_2 = ab0_3_1 - af3_2*ab0_2_1
        ab1_3_2 = ab1_3_1 - af3_2*ab1_2_1
        ab2_3_2 = ab2_3_1 - af3_2*ab2_2_1
        af4_2 = aa4_2_1*ap2
        aa4_3_2 = aa4_3_1 - af4_2*aa2_3_1
        aa4_4_2 = aa4_4_1 - af4_2*aa2_4_1
        aa4_5_2 = aa4_5_1 - af4_2*aa2_5_1
        ab0_4_2 = ab0_4_1 - af4_2*ab0_2_1
        ab1_4_2 = ab1_4_1 - af4_2*ab1_2_1
        ab2_4_2 = ab2_4_1 - af4_2*ab2_2_1
        af5_2 = aa5_2_1*ap2
        aa5_3_2 = aa5_3_1 - af5_2*aa2_3_1
        aa5_4_2 = aa5_4_1 - af5_2*aa2_4_1
        aa5_5_2 = aa5_5_1 - af5_2*aa2_5_1
        ab0_5_2 = ab0_5_1 - af5_2*ab0_2_1
        ab1_5_2 = ab1_5_1 - af5_2*ab1_2_1
        ab2_5_2 = ab2_5_1 - af5_2*ab2_2_1
        ap3 = 1.0/aa3_3_2
        af4_3 = aa4_3_2*ap3
        aa4_4_3 = aa4_4_2 - af4_3*aa3_4_2
        aa4_5_3 = aa4_5_2 - af4_3*aa3_5_2
        ab0_4_3 = ab0_4_2 - af4_3*ab0_3_2
        ab1_4_3 = ab1_4_2 - af4_3*ab1_3_2
        ab2_4_3 = ab2_4_2 - af4_3*ab2_3_2
        af5_3 = aa5_3_2*ap3
        aa5_4_3 = aa5_4_2 - af5_3*aa3_4_2
        aa5_5_3 = aa5_5_2 - af5_3*aa3_5_2
        ab0_5_3 = ab0_5_2 - af5_3*ab0_3_2
        ab1_5_3 = ab1_5_2 - af5_3*ab1_3_2
        ab2_5_3 = ab2_5_2 - af5_3*ab2_3_2
        ap4 = 1.0/aa4_4_3
        af5_4 = aa5_4_3*ap4
        aa5_5_4 = aa5_5_3 - af5_4*aa4_5_3
        ab0_5_4 = ab0_5_3 - af5_4*ab0_4_3
        ab1_5_4 = ab1_5_3 - af5_4*ab1_4_3
        ab2_5_4 = ab2_5_3 - af5_4*ab2_4_3
        ap5 = 1.0/aa5_5_4
        ax0_5 = ab0_5_4*ap5
        ax1_5 = ab1_5_4*ap5
        ax2_5 = ab2_5_4*ap5
        ax0_4 = (ab0_4_3 - aa4_5_3*ax0_5)*ap4
        ax1_4 = (ab1_4_3 - aa4_5_3*ax1_5)*ap4
        ax2_4 = (ab2_4_3 - aa4_5_3*ax2_5)*ap4
        ax0_3 = (ab0_3_2 - aa3_4_2*ax0_4 - aa3_5_2*ax0_5)*ap3
        ax1_3 = (ab1_3_2 - aa3_4_2*ax1_4 - aa3_5_2*ax1_5)*ap3
        ax2_3 = (ab2_3_2 - aa3_4_2*ax2_4 - aa3_5_2*ax2_5)*ap3
        ax0_2 = (ab0_2_1 - aa2_3_1*ax0_3 - aa2_4_1*ax0_4 - aa2_5_1*ax0_5)*ap2
        ax1_2 = (ab1_2_1 - aa2_3_1*ax1_3 - aa2_4_1*ax1_4 - aa2_5_1*ax1_5)*ap2
        ax2_2 = (ab2_2_1 - aa2_3_1*ax2_3 - aa2_4_1*ax2_4 - aa2_5_1*ax2_5)*ap2
        ax0_1 = (ab0_1_0 - aa1_2_0*ax0_2 - aa1_3_0*ax0_3 - aa1_4_0*ax0_4 - aa1_5_0*ax0_5)*ap1
        ax1_1 = (ab1_1_0 - aa1_2_0*ax1_2 - aa1_3_0*ax1_3 - aa1_4_0*ax1_4 - aa1_5_0*ax1_5)*ap1
        ax2_1 = (ab2_1_0 - aa1_2_0*ax2_2 - aa1_3_0*ax2_3 - aa1_4_0*ax2_4 - aa1_5_0*ax2_5)*ap1
        ax0_0 = (sB_0 - A_0_1*ax0_1 - A_0_2*ax0_2 - A_0_3*ax0_3 - A_0_4*ax0_4 - A_0_5*ax0_5)*ap0
        ax1_0 = (rA_0 - A_0_1*ax1_1 - A_0_2*ax1_2 - A_0_3*ax1_3 - A_0_4*ax1_4 - A_0_5*ax1_5)*ap0
        ax2_0 = (rC_0 - A_0_1*ax2_1 - A_0_2*ax2_2 - A_0_3*ax2_3 - A_0_4*ax2_4 - A_0_5*ax2_5)*ap0
        D0_star = -gamma*ax0_0
        DT_star = -gamma*ax1_0
        D_star = -gamma*ax2_0
        out[0, i] = D0_star
        out[1, i] = DT_star
        out[2, i] = D_star


@njit(cache=True)
def transport_sonine6(M, omega, phi, alpha, alpha0, gamma, dgamma, chi, dchi, chi0, dchi0, dmu0):
    """(D0*, D^T*, D*) in Sonine order 6 at one point (transport_block6)."""
    x = np.empty((12, 1))
    r = np.empty((3, 1))
    x[0, 0] = M
    x[1, 0] = omega
    x[2, 0] = phi
    x[3, 0] = alpha
    x[4, 0] = alpha0
    x[5, 0] = gamma
    x[6, 0] = dgamma
    x[7, 0] = chi
    x[8, 0] = dchi
    x[9, 0] = chi0
    x[10, 0] = dchi0
    x[11, 0] = dmu0
    _ = transport_block6(x, r, 1)
    return (r[0, 0], r[1, 0], r[2, 0])


@njit(cache=True)
def solve_gamma(M, omega, alpha, alpha0, chi, chi0):
    """Root of F(gamma) = gamma zeta0* - M zeta* (n4.1); returns (gamma, iterations).

    Start: in s = sqrt(M + gamma), (n4.1) is the depressed cubic s**3 + p s + q = 0
    (gamma_cubic; derivations/temperature_ratio.py::cubic), p < 0 <= -q, whose one positive
    root is its largest: Viete's s = m cos(acos(t)/3) (t <= 1) or m cosh(acosh(t)/3) (t > 1),
    m = 2 sqrt(-p/3), t = 3q/(p m). gamma = s**2 - M loses up to log10(M/gamma) digits,
    which Newton steps on F restore: after a step of relative size <= 1e-8 the error is
    ~(1e-8)**2, so that step is the last. Anything else (a non-finite start, a start
    below gamma_min, no convergence in 8 steps) falls back to the bracketed Newton
    iteration from the right (F is increasing and convex above gamma_min): no start luck.
    """
    lo = gamma_min(M, alpha0)
    p, q = gamma_cubic(M, omega, alpha, alpha0, chi, chi0)
    if q >= 0.0:
        return lo, 0  # q = 0 iff zeta* = 0 (alpha = 1): F(gamma_min) = -M zeta* = 0, the root
    m = 2.0 * math.sqrt(-p / 3.0)
    t = 3.0 * q / (p * m)
    if t <= 1.0:
        s = m * math.cos(math.acos(t) / 3.0)
    else:
        s = m * math.cosh(math.acosh(t) / 3.0)
    g = s * s - M
    iterations = 0
    if g > lo and math.isfinite(g):
        for _ in range(8):
            iterations += 1
            step = residual(g, M, omega, alpha, alpha0, chi, chi0) / residual_dgamma(g, M, omega, alpha, alpha0, chi, chi0)
            g -= step
            if abs(step) <= 1e-8 * g:
                if g > lo:
                    return g, iterations
                break
    hi = max(2.0 * lo, lo + 1.0)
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
def evaluate_sonine1(M, omega, phi, alpha, alpha0, gstar, use_dgamma, equipartition, standard_enskog, out):
    """``evaluate`` in Sonine order 1 (one compiled driver per order: a call in one order
    never compiles the kernels of the others)."""
    for i in range(M.shape[0]):
        chi, dchi, chi0, dchi0, dmu0 = closures(phi[i], omega[i])
        if standard_enskog:
            dmu0 = transfer_standard(phi[i], omega[i], chi0, dchi0)
        if equipartition:
            gamma, iterations = 1.0, 0
            dgamma_dphi_ = 0.0
        else:
            gamma, iterations = solve_gamma(M[i], omega[i], alpha[i], alpha0[i], chi, chi0)
            dgamma_dphi_ = dgamma_dphi(M[i], omega[i], alpha[i], alpha0[i], gamma, chi, dchi, chi0, dchi0)
        dgamma = dgamma_dphi_ if use_dgamma else 0.0
        p_star, beta, zeta_star, zeta0_star, nu_D_star = state(M[i], omega[i], phi[i], alpha[i], alpha0[i], gamma, chi, dchi, chi0)
        D0_star, DT_star, D_star = transport_sonine1(M[i], omega[i], phi[i], alpha[i], alpha0[i], gamma, dgamma, chi, dchi, chi0, dchi0, dmu0)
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



@njit(cache=True)
def evaluate_sonine2(M, omega, phi, alpha, alpha0, gstar, use_dgamma, equipartition, standard_enskog, out):
    """``evaluate`` in Sonine order 2 (one compiled driver per order: a call in one order
    never compiles the kernels of the others)."""
    for i in range(M.shape[0]):
        chi, dchi, chi0, dchi0, dmu0 = closures(phi[i], omega[i])
        if standard_enskog:
            dmu0 = transfer_standard(phi[i], omega[i], chi0, dchi0)
        if equipartition:
            gamma, iterations = 1.0, 0
            dgamma_dphi_ = 0.0
        else:
            gamma, iterations = solve_gamma(M[i], omega[i], alpha[i], alpha0[i], chi, chi0)
            dgamma_dphi_ = dgamma_dphi(M[i], omega[i], alpha[i], alpha0[i], gamma, chi, dchi, chi0, dchi0)
        dgamma = dgamma_dphi_ if use_dgamma else 0.0
        p_star, beta, zeta_star, zeta0_star, nu_D_star = state(M[i], omega[i], phi[i], alpha[i], alpha0[i], gamma, chi, dchi, chi0)
        D0_star, DT_star, D_star = transport_sonine2(M[i], omega[i], phi[i], alpha[i], alpha0[i], gamma, dgamma, chi, dchi, chi0, dchi0, dmu0)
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


@njit(cache=True)
def evaluate_sonine3(M, omega, phi, alpha, alpha0, gstar, use_dgamma, equipartition, standard_enskog, out):
    """``evaluate`` in Sonine order 3 (one compiled driver per order: a call in one order
    never compiles the kernels of the others), 128 points at a time: the state of each
    point, then transport_block3 on the block (vectorised), then Lambda."""
    x = np.empty((12, 128))
    r = np.empty((3, 128))
    aux = np.empty((2, 128))
    for start in range(0, M.shape[0], 128):
        b = min(128, M.shape[0] - start)
        for j in range(b):
            i = start + j
            chi, dchi, chi0, dchi0, dmu0 = closures(phi[i], omega[i])
            if standard_enskog:
                dmu0 = transfer_standard(phi[i], omega[i], chi0, dchi0)
            if equipartition:
                gamma, iterations = 1.0, 0
                dgamma_dphi_ = 0.0
            else:
                gamma, iterations = solve_gamma(M[i], omega[i], alpha[i], alpha0[i], chi, chi0)
                dgamma_dphi_ = dgamma_dphi(M[i], omega[i], alpha[i], alpha0[i], gamma, chi, dchi, chi0, dchi0)
            dgamma = dgamma_dphi_ if use_dgamma else 0.0
            p_star, beta, zeta_star, zeta0_star, nu_D_star = state(M[i], omega[i], phi[i], alpha[i], alpha0[i], gamma, chi, dchi, chi0)
            x[0, j] = M[i]
            x[1, j] = omega[i]
            x[2, j] = phi[i]
            x[3, j] = alpha[i]
            x[4, j] = alpha0[i]
            x[5, j] = gamma
            x[6, j] = dgamma
            x[7, j] = chi
            x[8, j] = dchi
            x[9, j] = chi0
            x[10, j] = dchi0
            x[11, j] = dmu0
            aux[0, j] = p_star
            aux[1, j] = beta
            out[i, 0] = gamma
            out[i, 1] = dgamma_dphi_
            out[i, 2] = chi
            out[i, 3] = chi0
            out[i, 4] = p_star
            out[i, 5] = beta
            out[i, 6] = zeta_star
            out[i, 7] = zeta0_star
            out[i, 8] = nu_D_star
            out[i, 13] = iterations
        transport_block3(x, r, b)
        for j in range(b):
            i = start + j
            p_star, beta = aux[0, j], aux[1, j]
            D0_star, DT_star, D_star = r[0, j], r[1, j], r[2, j]
            if math.isinf(gstar[i]):
                Lambda = strong_gravity_limit(beta, D0_star, D_star)
            else:
                Lambda = thermal_diffusion_factor(p_star, beta, D0_star, D_star, DT_star, gstar[i])
            out[i, 9] = D0_star
            out[i, 10] = D_star
            out[i, 11] = DT_star
            out[i, 12] = Lambda


@njit(cache=True)
def evaluate_sonine4(M, omega, phi, alpha, alpha0, gstar, use_dgamma, equipartition, standard_enskog, out):
    """``evaluate`` in Sonine order 4 (one compiled driver per order: a call in one order
    never compiles the kernels of the others), 128 points at a time: the state of each
    point, then transport_block4 on the block (vectorised), then Lambda."""
    x = np.empty((12, 128))
    r = np.empty((3, 128))
    aux = np.empty((2, 128))
    for start in range(0, M.shape[0], 128):
        b = min(128, M.shape[0] - start)
        for j in range(b):
            i = start + j
            chi, dchi, chi0, dchi0, dmu0 = closures(phi[i], omega[i])
            if standard_enskog:
                dmu0 = transfer_standard(phi[i], omega[i], chi0, dchi0)
            if equipartition:
                gamma, iterations = 1.0, 0
                dgamma_dphi_ = 0.0
            else:
                gamma, iterations = solve_gamma(M[i], omega[i], alpha[i], alpha0[i], chi, chi0)
                dgamma_dphi_ = dgamma_dphi(M[i], omega[i], alpha[i], alpha0[i], gamma, chi, dchi, chi0, dchi0)
            dgamma = dgamma_dphi_ if use_dgamma else 0.0
            p_star, beta, zeta_star, zeta0_star, nu_D_star = state(M[i], omega[i], phi[i], alpha[i], alpha0[i], gamma, chi, dchi, chi0)
            x[0, j] = M[i]
            x[1, j] = omega[i]
            x[2, j] = phi[i]
            x[3, j] = alpha[i]
            x[4, j] = alpha0[i]
            x[5, j] = gamma
            x[6, j] = dgamma
            x[7, j] = chi
            x[8, j] = dchi
            x[9, j] = chi0
            x[10, j] = dchi0
            x[11, j] = dmu0
            aux[0, j] = p_star
            aux[1, j] = beta
            out[i, 0] = gamma
            out[i, 1] = dgamma_dphi_
            out[i, 2] = chi
            out[i, 3] = chi0
            out[i, 4] = p_star
            out[i, 5] = beta
            out[i, 6] = zeta_star
            out[i, 7] = zeta0_star
            out[i, 8] = nu_D_star
            out[i, 13] = iterations
        transport_block4(x, r, b)
        for j in range(b):
            i = start + j
            p_star, beta = aux[0, j], aux[1, j]
            D0_star, DT_star, D_star = r[0, j], r[1, j], r[2, j]
            if math.isinf(gstar[i]):
                Lambda = strong_gravity_limit(beta, D0_star, D_star)
            else:
                Lambda = thermal_diffusion_factor(p_star, beta, D0_star, D_star, DT_star, gstar[i])
            out[i, 9] = D0_star
            out[i, 10] = D_star
            out[i, 11] = DT_star
            out[i, 12] = Lambda


@njit(cache=True)
def evaluate_sonine5(M, omega, phi, alpha, alpha0, gstar, use_dgamma, equipartition, standard_enskog, out):
    """``evaluate`` in Sonine order 5 (one compiled driver per order: a call in one order
    never compiles the kernels of the others), 128 points at a time: the state of each
    point, then transport_block5 on the block (vectorised), then Lambda."""
    x = np.empty((12, 128))
    r = np.empty((3, 128))
    aux = np.empty((2, 128))
    for start in range(0, M.shape[0], 128):
        b = min(128, M.shape[0] - start)
        for j in range(b):
            i = start + j
            chi, dchi, chi0, dchi0, dmu0 = closures(phi[i], omega[i])
            if standard_enskog:
                dmu0 = transfer_standard(phi[i], omega[i], chi0, dchi0)
            if equipartition:
                gamma, iterations = 1.0, 0
                dgamma_dphi_ = 0.0
            else:
                gamma, iterations = solve_gamma(M[i], omega[i], alpha[i], alpha0[i], chi, chi0)
                dgamma_dphi_ = dgamma_dphi(M[i], omega[i], alpha[i], alpha0[i], gamma, chi, dchi, chi0, dchi0)
            dgamma = dgamma_dphi_ if use_dgamma else 0.0
            p_star, beta, zeta_star, zeta0_star, nu_D_star = state(M[i], omega[i], phi[i], alpha[i], alpha0[i], gamma, chi, dchi, chi0)
            x[0, j] = M[i]
            x[1, j] = omega[i]
            x[2, j] = phi[i]
            x[3, j] = alpha[i]
            x[4, j] = alpha0[i]
            x[5, j] = gamma
            x[6, j] = dgamma
            x[7, j] = chi
            x[8, j] = dchi
            x[9, j] = chi0
            x[10, j] = dchi0
            x[11, j] = dmu0
            aux[0, j] = p_star
            aux[1, j] = beta
            out[i, 0] = gamma
            out[i, 1] = dgamma_dphi_
            out[i, 2] = chi
            out[i, 3] = chi0
            out[i, 4] = p_star
            out[i, 5] = beta
            out[i, 6] = zeta_star
            out[i, 7] = zeta0_star
            out[i, 8] = nu_D_star
            out[i, 13] = iterations
        transport_block5(x, r, b)
        for j in range(b):
            i = start + j
            p_star, beta = aux[0, j], aux[1, j]
            D0_star, DT_star, D_star = r[0, j], r[1, j], r[2, j]
            if math.isinf(gstar[i]):
                Lambda = strong_gravity_limit(beta, D0_star, D_star)
            else:
                Lambda = thermal_diffusion_factor(p_star, beta, D0_star, D_star, DT_star, gstar[i])
            out[i, 9] = D0_star
            out[i, 10] = D_star
            out[i, 11] = DT_star
            out[i, 12] = Lambda


@njit(cache=True)
def evaluate_sonine6(M, omega, phi, alpha, alpha0, gstar, use_dgamma, equipartition, standard_enskog, out):
    """``evaluate`` in Sonine order 6 (one compiled driver per order: a call in one order
    never compiles the kernels of the others), 128 points at a time: the state of each
    point, then transport_block6 on the block (vectorised), then Lambda."""
    x = np.empty((12, 128))
    r = np.empty((3, 128))
    aux = np.empty((2, 128))
    for start in range(0, M.shape[0], 128):
        b = min(128, M.shape[0] - start)
        for j in range(b):
            i = start + j
            chi, dchi, chi0, dchi0, dmu0 = closures(phi[i], omega[i])
            if standard_enskog:
                dmu0 = transfer_standard(phi[i], omega[i], chi0, dchi0)
            if equipartition:
                gamma, iterations = 1.0, 0
                dgamma_dphi_ = 0.0
            else:
                gamma, iterations = solve_gamma(M[i], omega[i], alpha[i], alpha0[i], chi, chi0)
                dgamma_dphi_ = dgamma_dphi(M[i], omega[i], alpha[i], alpha0[i], gamma, chi, dchi, chi0, dchi0)
            dgamma = dgamma_dphi_ if use_dgamma else 0.0
            p_star, beta, zeta_star, zeta0_star, nu_D_star = state(M[i], omega[i], phi[i], alpha[i], alpha0[i], gamma, chi, dchi, chi0)
            x[0, j] = M[i]
            x[1, j] = omega[i]
            x[2, j] = phi[i]
            x[3, j] = alpha[i]
            x[4, j] = alpha0[i]
            x[5, j] = gamma
            x[6, j] = dgamma
            x[7, j] = chi
            x[8, j] = dchi
            x[9, j] = chi0
            x[10, j] = dchi0
            x[11, j] = dmu0
            aux[0, j] = p_star
            aux[1, j] = beta
            out[i, 0] = gamma
            out[i, 1] = dgamma_dphi_
            out[i, 2] = chi
            out[i, 3] = chi0
            out[i, 4] = p_star
            out[i, 5] = beta
            out[i, 6] = zeta_star
            out[i, 7] = zeta0_star
            out[i, 8] = nu_D_star
            out[i, 13] = iterations
        transport_block6(x, r, b)
        for j in range(b):
            i = start + j
            p_star, beta = aux[0, j], aux[1, j]
            D0_star, DT_star, D_star = r[0, j], r[1, j], r[2, j]
            if math.isinf(gstar[i]):
                Lambda = strong_gravity_limit(beta, D0_star, D_star)
            else:
                Lambda = thermal_diffusion_factor(p_star, beta, D0_star, D_star, DT_star, gstar[i])
            out[i, 9] = D0_star
            out[i, 10] = D_star
            out[i, 11] = DT_star
            out[i, 12] = Lambda


#: The compiled driver of each Sonine order.
DRIVERS = {1: evaluate_sonine1, 2: evaluate_sonine2, 3: evaluate_sonine3, 4: evaluate_sonine4, 5: evaluate_sonine5, 6: evaluate_sonine6, }


def evaluate(M, omega, phi, alpha, alpha0, gstar, order, use_dgamma, equipartition, out, standard_enskog=False):
    """Fill out[i, :] with FIELDS for each parameter point i (flat float64 arrays).

    order: Sonine order; use_dgamma=False drops d gamma/d phi (the criterion of
    the paper's Ref. [G08]); equipartition=True imposes T0 = T (gamma = 1);
    standard_enskog=True solves the standard Enskog equation (chi0 at the midpoint of the
    centres) instead of the paper's revised one: D* only changes.
    gstar = -inf selects the |g*| -> infinity limit: the Lambda column then holds
    lim Lambda/|g*| = (D0* + D*)/(beta D0*).
    """
    if order not in DRIVERS:
        raise ValueError(f"order must be one of {sorted(DRIVERS)}, got {order!r}")
    DRIVERS[order](M, omega, phi, alpha, alpha0, gstar, use_dgamma, equipartition, bool(standard_enskog), out)
