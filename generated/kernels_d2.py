# GENERATED FILE - DO NOT EDIT.
# Emitted by tools/regenerate.py from the SymPy derivations
#   derivations/closures.py, derivations/contact_rule.py, derivations/equation_of_state.py, derivations/cooling_rates.py, derivations/temperature_ratio.py, derivations/first_sonine.py, derivations/thermal_diffusion_factor.py, derivations/second_sonine.py, derivations/collision_integrals.py, derivations/higher_sonine.py, derivations/tables/moments_d2.json
# through the template tools/templates/dimension_module.py.j2.
# sources-sha256: 886bb6a31d67d0bf278d33cfaf827e847858f871f6814adcfcbd1d404bb78254
# Regenerate with:  python -m tools.regenerate
"""Numeric kernels for d = 2 (hard disks: Henderson chi, Jenkins-Mancini chi0 and mu0 (virial route)).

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

D = 2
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
    """(chi, dchi/dphi, chi0, dchi0/dphi, phi d(mu0/T)/dphi): hard disks: Henderson chi, Jenkins-Mancini chi0 and mu0 (virial route). (7.2)-(7.4)"""
    t0 = 1 - (7.0/16.0)*phi
    t1 = phi - 1
    t2 = -t1
    t3 = t2**(-2)
    t4 = t2**(-3)
    t5 = omega*phi
    t6 = 1/(omega + 1)
    t7 = ((9.0/8.0))*t3*t6
    t8 = omega**2
    t9 = phi**2
    chi = t0*t3
    dchi = 2*t0*t4 - (7.0/16.0)*t3
    chi0 = t5*t7 + 1/t2
    dchi0 = omega*t7 + t3 + ((9.0/4.0))*t4*t5*t6
    dmu0 = -(1.0/8.0)*phi*(-2*omega*t9 + 16*omega + 9*phi*t8 - 16*phi - 14*t5 + t8*t9 + 8*t8 + 8*t9 + 8)/t1**3
    return (chi, dchi, chi0, dchi0, dmu0)


@njit(cache=True)
def transfer_standard(phi, omega, chi0, dchi0):
    """X(1/2) = 2^d phi ((1+omega)/2)^d (chi0 + phi dchi0/2): the grad-n transfer coefficient of the standard Enskog equation (chi0 at the midpoint), in the slot of phi d(mu0/T)/dphi. (K6)"""
    dmu0 = ((1.0/2.0))*phi*(2*chi0 + dchi0*phi)*(omega + 1)**2
    return dmu0


@njit(cache=True)
def contact_transfer(phi, omega, chi0, dchi0, c):
    """X(c): the grad-n transfer coefficient with chi0 read at the fraction c of sigma12 from the intruder. (K6)"""
    X = phi*(omega + 1)**2*(c*dchi0*phi + chi0)
    return X


@njit(cache=True)
def consistent_contact(phi, omega, chi0, dchi0, dmu0):
    """c* with X(c*) = phi d(mu0/T)/dphi: the contact point of the revised equation. (K8)"""
    t0 = chi0*phi
    c_star = -(-dmu0 + omega**2*t0 + 2*omega*t0 + t0)/(dchi0*phi**2*(omega + 1)**2)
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
def gamma_cubic(M, omega, alpha, alpha0, chi, chi0):
    """(p, q): (n4.1) is s**3 + p s + q = 0 in s = sqrt(M + gamma); the solver's start."""
    t0 = 2*M
    t1 = 1/(-alpha0 + t0 + 1)
    t2 = M + 1
    p = -t0*t1*t2
    q = math.sqrt(2)*math.sqrt(M)**3*chi*t1*t2**2*(alpha - 1)*(alpha + 1)/(chi0*(alpha0 + 1)*(omega + 1))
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
        t2 = math.sqrt(theta)**3
        t3 = math.sqrt(math.pi)
        t4 = ((1.0/2.0))*omega + (1.0/2.0)
        t5 = chi0*t3*t4
        t6 = t5/t2
        t7 = kappa*t6
        t8 = ((1.0/2.0))*kappa
        t9 = 1/t1
        t10 = t6*t9
        t11 = (1.0/math.sqrt(t0)**3)
        t12 = ((1.0/8.0))*t11
        t13 = math.sqrt(2)*chi*t3
        t14 = t13*(alpha - 1)*(alpha + 1)
        t15 = 2*kappa
        t16 = kappa**2
        t17 = t16*theta
        t18 = 3*kappa
        t19 = 6*kappa
        t20 = kappa*theta
        t21 = t11*t6
        t22 = ((3.0/4.0))*kappa
        t23 = ((3.0/2.0))*kappa
        t24 = (1.0/math.sqrt(t0)**5)
        t25 = t24*t6
        t26 = 12*kappa
        t27 = kappa**4
        t28 = kappa**3
        t29 = 3*t14
        t30 = ((15.0/2.0))*kappa
        t31 = 30*kappa
        t32 = 45*kappa
        t33 = (1.0/math.sqrt(t0)**7)
        t34 = ((45.0/8.0))*kappa
        t35 = ((45.0/2.0))*kappa
        t36 = ((135.0/4.0))*kappa
        t37 = 1/theta
        t38 = chi*phi*theta
        t39 = alpha*t38
        t40 = math.pi*chi0*t37*t4**2
        t41 = -t8*theta - t8
        t42 = 4*phi
        t43 = t42/math.pi
        t44 = 2*t37
        t45 = theta**2
        t46 = ((3.0/4.0))*t28
        t47 = kappa*(t22 + (-9.0/4.0)) + (3.0/2.0)
        t48 = t46*theta
        t49 = kappa*t47 + theta*(t16*(t23 + (-9.0/4.0)) + t48)
        t50 = t16*(kappa*(kappa*((75.0/16.0) - (15.0/16.0)*kappa) + (-15.0/2.0)) + (15.0/4.0))
        t51 = kappa**5*theta
        t52 = ((45.0/16.0))*kappa
        t53 = t52 + (-75.0/16.0)
        t54 = t50 + theta*(t28*(kappa*((75.0/8.0) - t52) + (-15.0/2.0)) + theta*(-t27*t53 - (15.0/16.0)*t51))
        t55 = dmu0*t37
        t56 = dchi*phi**2*theta
        t57 = dgamma*phi/gamma
        t58 = t5*math.sqrt(theta)
        t59 = t2*t5
        t60 = 6*alpha
        t61 = ((1.0/2.0))*alpha + (1.0/2.0)
        t62 = ((1.0/4.0))*t61
        t63 = ((3.0/2.0))*alpha
        t64 = ((1.0/8.0))*t61
        t65 = 60*alpha
        t66 = 45*alpha
        t67 = ((1.0/16.0))*t61
        t68 = math.pi*chi
        t69 = t61*(t63 - 3) + (3.0/2.0)
        t70 = t61*(t61*(15 - (15.0/4.0)*alpha) - 15) + (15.0/4.0)
        t71 = t61**2
        t72 = t68*t71
        t73 = t42*(chi + ((1.0/2.0))*dchi*phi)
        A_0_0 = t1*t7
        A_0_1 = -t10*t8
        A_0_2 = -t12*t7
        A_1_0 = -t10*(kappa*(kappa*(t15 + (-13.0/2.0)) + (11.0/2.0)) + theta*(kappa*(kappa*(4*kappa + (-17.0/2.0)) + 4) + t17*(t15 - 2))) - t14
        A_1_1 = -t21*(kappa*(kappa*((39.0/4.0) - t18) + (-41.0/4.0)) + theta*(kappa*(kappa*((69.0/4.0) - t19) - 17) + t20*(kappa*((15.0/2.0) - t18) - 6)))
        A_1_2 = -t25*(kappa*(kappa*(t22 + (-39.0/16.0)) + (49.0/16.0)) + theta*(kappa*(kappa*(t23 + (-87.0/16.0)) + 7) + t20*(kappa*(t22 - 3) + (9.0/2.0))))
        A_2_0 = -t21*(kappa*(kappa*(kappa*(kappa*((31.0/2.0) - t18) - 27) + (69.0/4.0)) + (-19.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*((99.0/2.0) - t26) - 66) + (123.0/4.0)) - 3) + theta*(t16*(kappa*(kappa*((111.0/2.0) - 18*kappa) - 51) + (27.0/2.0)) + theta*(t27*theta*(3 - t18) + t28*(kappa*((49.0/2.0) - t26) - 12)))))
        A_2_1 = -t25*(kappa*(kappa*(kappa*(kappa*(t30 + (-155.0/4.0)) + (147.0/2.0)) + (-501.0/8.0)) + (359.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t31 + (-545.0/4.0)) + 231) + (-1437.0/8.0)) + 59) + theta*(kappa*(kappa*(kappa*(kappa*(t32 + (-705.0/4.0)) + (519.0/2.0)) + (-351.0/2.0)) + (99.0/2.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t31 + (-395.0/4.0)) + 120) + (-129.0/2.0)) + 12) + t17*(kappa*(kappa*(t30 - 20) + 18) - 6))))) - t29
        A_2_2 = -t33*t6*(kappa*(kappa*(kappa*(kappa*((465.0/16.0) - t34) + (-477.0/8.0)) + (1971.0/32.0)) + (-2061.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*((1785.0/16.0) - t35) + (-891.0/4.0)) + (7209.0/32.0)) + (-927.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*((2565.0/16.0) - t36) + (-2469.0/8.0)) + (4851.0/16.0)) + (-303.0/2.0)) + theta*(kappa*(kappa*(kappa*(kappa*((1635.0/16.0) - t35) + (-375.0/2.0)) + (351.0/2.0)) - 84) + t20*(kappa*(kappa*(kappa*((195.0/8.0) - t34) - 42) + 36) - 15)))))
        sB_0 = -t37
        sB_1 = 0.0
        sB_2 = 0.0
        sA_0 = t37*(t38 + t39 + theta - 1) + t43*(t40*t41 + t40*t8)
        sA_1 = t43*(t40*t49 - t40*(kappa*t47 - t45*t46)) + t44
        sA_2 = t43*(t40*t54 - t40*(t45*(t27*t53 + ((15.0/8.0))*t51) + t50))
        sC_0 = t37*(alpha*t56 + 2*t38 + 2*t39 + t56 - t57 + theta) + t41*t55
        sC_1 = t44*t57 + t49*t55
        sC_2 = t54*t55
        K_0_0 = t58*t8*t9
        K_0_1 = kappa*t12*t59
        K_1_0 = -t11*t58*(kappa*(kappa*(t18 + (-9.0/4.0)) + (-3.0/4.0)) + theta*(t16*(t19 + (-9.0/4.0)) + 3*t28*theta))
        K_1_1 = -t24*t59*(kappa*(kappa*(-t22 + (-9.0/16.0)) + (-9.0/16.0)) + theta*(t16*(-t23 + (-9.0/16.0)) - t48))
        K_2_0 = -t24*t58*(kappa*(kappa*(kappa*(kappa*((75.0/4.0) - t30) + (-15.0/2.0)) + (-15.0/8.0)) + (-15.0/16.0)) + theta*(t16*(kappa*(kappa*((225.0/4.0) - t31) - 15) + (-15.0/8.0)) + theta*(t28*(kappa*((225.0/4.0) - t32) + (-15.0/2.0)) + theta*(t27*((75.0/4.0) - t31) - (15.0/2.0)*t51))))
        K_2_1 = -t33*t59*(kappa*(kappa*(kappa*(kappa*(t34 + (-75.0/16.0)) + (-15.0/8.0)) + (-45.0/32.0)) + (-75.0/64.0)) + theta*(t16*(kappa*(kappa*(t35 + (-225.0/16.0)) + (-15.0/4.0)) + (-45.0/32.0)) + theta*(t28*(kappa*(t36 + (-225.0/16.0)) + (-15.0/8.0)) + theta*(t27*(t35 + (-75.0/16.0)) + ((45.0/8.0))*t51))))
        G_0_0 = -t13*(t62*(t61*((57.0/2.0) - t60) + (-133.0/4.0)) + t62*(t61*(t60 + (3.0/2.0)) + (-3.0/4.0)))
        G_0_1 = -t13*(t64*(t61*(-t63 + (-21.0/8.0)) + (-9.0/16.0)) + t64*(t61*(t63 + (-75.0/8.0)) + (233.0/16.0)))
        G_1_0 = -t13*(t64*(t61*(t61*(t61*(90 - t65) - 30) + (-15.0/4.0)) + (-15.0/16.0)) + t64*(t61*(t61*(t61*(t65 - 410) + 702) + (-1953.0/4.0)) + (2287.0/16.0))) - t29
        G_1_1 = -t13*(t67*(t61*(t61*(t61*((765.0/2.0) - t66) + (-1641.0/2.0)) + (12825.0/16.0)) + (-25509.0/64.0)) + t67*(t61*(t61*(t61*(t66 + (15.0/2.0)) + (-15.0/2.0)) + (-45.0/16.0)) + (-75.0/64.0)))
        gA_0 = t43*(math.pi*chi*t61*t69 - t61*t68*((3.0/8.0) - (9.0/8.0)*alpha)) + 2
        gA_1 = t43*(t70*t72 - t72*(t61*(t61*(((15.0/8.0))*alpha + (15.0/8.0)) + (-15.0/2.0)) + (15.0/4.0)))
        gB_0 = t61*t69*t73
        gB_1 = t70*t71*t73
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
        t2 = math.sqrt(theta)**3
        t3 = math.sqrt(math.pi)
        t4 = ((1.0/2.0))*omega + (1.0/2.0)
        t5 = chi0*t3*t4
        t6 = t5/t2
        t7 = kappa*t6
        t8 = ((1.0/2.0))*kappa
        t9 = 1/t1
        t10 = t6*t9
        t11 = ((1.0/8.0))*kappa
        t12 = (1.0/math.sqrt(t0)**3)
        t13 = t12*t6
        t14 = (1.0/math.sqrt(t0)**5)
        t15 = ((1.0/16.0))*t14
        t16 = math.sqrt(2)*chi*t3
        t17 = t16*(alpha - 1)*(alpha + 1)
        t18 = 2*kappa
        t19 = kappa**2
        t20 = t19*theta
        t21 = 4*kappa
        t22 = 3*kappa
        t23 = 6*kappa
        t24 = kappa*theta
        t25 = ((3.0/4.0))*kappa
        t26 = ((3.0/2.0))*kappa
        t27 = t14*t6
        t28 = ((1.0/4.0))*kappa
        t29 = (1.0/math.sqrt(t0)**7)
        t30 = t29*t6
        t31 = 12*kappa
        t32 = kappa**4
        t33 = t32*theta
        t34 = kappa**3
        t35 = 3*t17
        t36 = ((15.0/2.0))*kappa
        t37 = 30*kappa
        t38 = 45*kappa
        t39 = ((45.0/8.0))*kappa
        t40 = ((45.0/2.0))*kappa
        t41 = ((135.0/4.0))*kappa
        t42 = ((15.0/16.0))*kappa
        t43 = ((15.0/4.0))*kappa
        t44 = (1.0/math.sqrt(t0)**9)
        t45 = t44*t6
        t46 = 24*kappa
        t47 = 60*kappa
        t48 = kappa**6
        t49 = kappa**5
        t50 = 14*kappa
        t51 = 84*kappa
        t52 = 210*kappa
        t53 = 280*kappa
        t54 = 6*t17
        t55 = ((35.0/2.0))*kappa
        t56 = 105*kappa
        t57 = ((525.0/2.0))*kappa
        t58 = 350*kappa
        t59 = (1.0/math.sqrt(t0)**11)
        t60 = ((35.0/4.0))*kappa
        t61 = ((105.0/2.0))*kappa
        t62 = ((525.0/4.0))*kappa
        t63 = 175*kappa
        t64 = 1/theta
        t65 = chi*phi*theta
        t66 = alpha*t65
        t67 = math.pi*chi0*t4**2*t64
        t68 = -t8*theta - t8
        t69 = 4*phi
        t70 = t69/math.pi
        t71 = 2*t64
        t72 = theta**2
        t73 = ((3.0/4.0))*t34
        t74 = kappa*(t25 + (-9.0/4.0)) + (3.0/2.0)
        t75 = t73*theta
        t76 = kappa*t74 + theta*(t19*(t26 + (-9.0/4.0)) + t75)
        t77 = t19*(kappa*(kappa*((75.0/16.0) - t42) + (-15.0/2.0)) + (15.0/4.0))
        t78 = t49*theta
        t79 = ((45.0/16.0))*kappa
        t80 = t79 + (-75.0/16.0)
        t81 = ((15.0/16.0))*t78
        t82 = t77 + theta*(t34*(kappa*((75.0/8.0) - t79) + (-15.0/2.0)) + theta*(-t32*t80 - t81))
        t83 = t34*(kappa*(kappa*(kappa*(((35.0/32.0))*kappa + (-245.0/32.0)) + (315.0/16.0)) + (-175.0/8.0)) + (35.0/4.0))
        t84 = ((105.0/16.0))*kappa + (-735.0/32.0)
        t85 = kappa**7*theta
        t86 = ((35.0/8.0))*kappa
        t87 = t83 + theta*(t32*(kappa*(kappa*(t86 + (-735.0/32.0)) + (315.0/8.0)) + (-175.0/8.0)) + theta*(t49*(kappa*t84 + (315.0/16.0)) + theta*(t48*(t86 + (-245.0/32.0)) + ((35.0/32.0))*t85)))
        t88 = dmu0*t64
        t89 = dchi*phi**2*theta
        t90 = dgamma*phi/gamma
        t91 = t5*math.sqrt(theta)
        t92 = t2*t5
        t93 = t5*math.sqrt(theta)**5
        t94 = t34*theta
        t95 = 6*alpha
        t96 = ((1.0/2.0))*alpha + (1.0/2.0)
        t97 = ((1.0/4.0))*t96
        t98 = ((3.0/2.0))*alpha
        t99 = ((1.0/8.0))*t96
        t100 = ((1.0/4.0))*alpha
        t101 = ((1.0/16.0))*t96
        t102 = 60*alpha
        t103 = 45*alpha
        t104 = ((15.0/2.0))*alpha
        t105 = ((1.0/32.0))*t96
        t106 = 448*alpha
        t107 = 560*alpha
        t108 = 280*alpha
        t109 = ((1.0/64.0))*t96
        t110 = math.pi*chi
        t111 = t96*(t98 - 3) + (3.0/2.0)
        t112 = t96*(t96*(15 - (15.0/4.0)*alpha) - 15) + (15.0/4.0)
        t113 = t96**2
        t114 = t110*t113
        t115 = ((35.0/4.0))*alpha
        t116 = t96**3
        t117 = t96*(t96*(t96*(t115 + (-105.0/2.0)) + (315.0/4.0)) + (-175.0/4.0)) + (35.0/4.0)
        t118 = t69*(chi + ((1.0/2.0))*dchi*phi)
        A_0_0 = t1*t7
        A_0_1 = -t10*t8
        A_0_2 = -t11*t13
        A_0_3 = -t15*t7
        A_1_0 = -t10*(kappa*(kappa*(t18 + (-13.0/2.0)) + (11.0/2.0)) + theta*(kappa*(kappa*(t21 + (-17.0/2.0)) + 4) + t20*(t18 - 2))) - t17
        A_1_1 = -t13*(kappa*(kappa*((39.0/4.0) - t22) + (-41.0/4.0)) + theta*(kappa*(kappa*((69.0/4.0) - t23) - 17) + t24*(kappa*((15.0/2.0) - t22) - 6)))
        A_1_2 = -t27*(kappa*(kappa*(t25 + (-39.0/16.0)) + (49.0/16.0)) + theta*(kappa*(kappa*(t26 + (-87.0/16.0)) + 7) + t24*(kappa*(t25 - 3) + (9.0/2.0))))
        A_1_3 = -t30*(kappa*(kappa*(t11 + (-13.0/32.0)) + (19.0/32.0)) + theta*(kappa*(kappa*(t28 + (-35.0/32.0)) + (13.0/8.0)) + t24*(kappa*(t11 + (-11.0/16.0)) + (3.0/2.0))))
        A_2_0 = -t13*(kappa*(kappa*(kappa*(kappa*((31.0/2.0) - t22) - 27) + (69.0/4.0)) + (-19.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*((99.0/2.0) - t31) - 66) + (123.0/4.0)) - 3) + theta*(t19*(kappa*(kappa*((111.0/2.0) - 18*kappa) - 51) + (27.0/2.0)) + theta*(t33*(3 - t22) + t34*(kappa*((49.0/2.0) - t31) - 12)))))
        A_2_1 = -t27*(kappa*(kappa*(kappa*(kappa*(t36 + (-155.0/4.0)) + (147.0/2.0)) + (-501.0/8.0)) + (359.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t37 + (-545.0/4.0)) + 231) + (-1437.0/8.0)) + 59) + theta*(kappa*(kappa*(kappa*(kappa*(t38 + (-705.0/4.0)) + (519.0/2.0)) + (-351.0/2.0)) + (99.0/2.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t37 + (-395.0/4.0)) + 120) + (-129.0/2.0)) + 12) + t20*(kappa*(kappa*(t36 - 20) + 18) - 6))))) - t35
        A_2_2 = -t30*(kappa*(kappa*(kappa*(kappa*((465.0/16.0) - t39) + (-477.0/8.0)) + (1971.0/32.0)) + (-2061.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*((1785.0/16.0) - t40) + (-891.0/4.0)) + (7209.0/32.0)) + (-927.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*((2565.0/16.0) - t41) + (-2469.0/8.0)) + (4851.0/16.0)) + (-303.0/2.0)) + theta*(kappa*(kappa*(kappa*(kappa*((1635.0/16.0) - t40) + (-375.0/2.0)) + (351.0/2.0)) - 84) + t24*(kappa*(kappa*(kappa*((195.0/8.0) - t39) - 42) + 36) - 15)))))
        A_2_3 = -t45*(kappa*(kappa*(kappa*(kappa*(t42 + (-155.0/32.0)) + (171.0/16.0)) + (-813.0/64.0)) + (1079.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t43 + (-645.0/32.0)) + (363.0/8.0)) + (-3513.0/64.0)) + (147.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t39 + (-1005.0/32.0)) + (1167.0/16.0)) - 90) + (987.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t43 + (-695.0/32.0)) + (105.0/2.0)) + (-1077.0/16.0)) + 47) + t24*(kappa*(kappa*(kappa*(t42 + (-45.0/8.0)) + (57.0/4.0)) + (-39.0/2.0)) + 15)))))
        A_3_0 = -t27*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t21 + (-57.0/2.0)) + (153.0/2.0)) + (-375.0/4.0)) + (195.0/4.0)) + (-99.0/16.0)) + (-9.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t46 + (-293.0/2.0)) + 330) + (-1325.0/4.0)) + (275.0/2.0)) + (-219.0/16.0)) - 1) + theta*(t19*(kappa*(kappa*(kappa*(kappa*(t47 - 305) + 555) + (-1725.0/4.0)) + (515.0/4.0)) + (-15.0/2.0)) + theta*(t34*(kappa*(kappa*(kappa*(80*kappa - 325) + 450) + (-975.0/4.0)) + 40) + theta*(t32*(kappa*(kappa*(t47 + (-365.0/2.0)) + (345.0/2.0)) - 50) + theta*(t48*theta*(t21 - 4) + t49*(kappa*(t46 + (-97.0/2.0)) + 24)))))))
        A_3_1 = -t30*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((399.0/4.0) - t50) + (-1119.0/4.0)) + (3121.0/8.0)) + (-2229.0/8.0)) + (2901.0/32.0)) + (-241.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2149.0/4.0) - t51) - 1356) + (13701.0/8.0)) + (-4465.0/4.0)) + (10635.0/32.0)) + (-201.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(1190 - t52) + (-5325.0/2.0)) + (23865.0/8.0)) + (-13765.0/8.0)) + (7179.0/16.0)) + (-57.0/2.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2765.0/2.0) - t53) - 2685) + (20695.0/8.0)) - 1255) + 261) - 12) + theta*(t19*(kappa*(kappa*(kappa*(kappa*((3535.0/4.0) - t52) + (-5775.0/4.0)) + (4545.0/4.0)) - 420) + 54) + theta*(t33*(kappa*(kappa*((77.0/2.0) - t50) - 36) + 12) + t34*(kappa*(kappa*(kappa*((1169.0/4.0) - t51) - 381) + 222) - 48)))))))
        A_3_2 = -t45*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t55 + (-1995.0/16.0)) + (5835.0/16.0)) + (-18085.0/32.0)) + (15849.0/32.0)) + (-30537.0/128.0)) + (6949.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t56 + (-11235.0/16.0)) + (7785.0/4.0)) + (-92235.0/32.0)) + (38865.0/16.0)) + (-144765.0/128.0)) + (3987.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t57 + (-13125.0/8.0)) + (34245.0/8.0)) + (-192075.0/32.0)) + (153945.0/32.0)) + (-68409.0/32.0)) + (7197.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t58 + (-16275.0/8.0)) + (19815.0/4.0)) + (-207825.0/32.0)) + (9735.0/2.0)) + (-16179.0/8.0)) + 394) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t57 + (-22575.0/16.0)) + (50715.0/16.0)) + (-30525.0/8.0)) + (5205.0/2.0)) - 972) + 165) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t56 + (-8295.0/16.0)) + (2115.0/2.0)) + (-4545.0/4.0)) + 672) - 207) + 24) + t20*(kappa*(kappa*(kappa*(kappa*(t55 + (-315.0/4.0)) + (285.0/2.0)) - 130) + 60) - 12))))))) - t54
        A_3_3 = -t59*t6*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1995.0/32.0) - t60) + (-6075.0/32.0)) + (20565.0/64.0)) + (-20937.0/64.0)) + (51561.0/256.0)) + (-17941.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((11725.0/32.0) - t61) + (-4395.0/4.0)) + (117565.0/64.0)) + (-59245.0/32.0)) + (289347.0/256.0)) + (-24991.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((7175.0/8.0) - t62) + (-42285.0/16.0)) + (278625.0/64.0)) + (-277225.0/64.0)) + (334821.0/128.0)) + (-28617.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((18725.0/16.0) - t63) + (-27045.0/8.0)) + (349975.0/64.0)) + (-42805.0/8.0)) + (50913.0/16.0)) + (-4293.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((27475.0/32.0) - t62) + (-77595.0/32.0)) + (122675.0/32.0)) + (-14665.0/4.0)) + (17061.0/8.0)) + (-1405.0/2.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((10745.0/32.0) - t61) + (-7395.0/8.0)) + (11355.0/8.0)) - 1313) + (1473.0/2.0)) - 234) + t24*(kappa*(kappa*(kappa*(kappa*(kappa*((875.0/16.0) - t60) + (-585.0/4.0)) + (865.0/4.0)) - 190) + 99) - 28)))))))
        sB_0 = -t64
        sB_1 = 0.0
        sB_2 = 0.0
        sB_3 = 0.0
        sA_0 = t64*(t65 + t66 + theta - 1) + t70*(t67*t68 + t67*t8)
        sA_1 = t70*(t67*t76 - t67*(kappa*t74 - t72*t73)) + t71
        sA_2 = t70*(t67*t82 - t67*(t72*(t32*t80 + ((15.0/8.0))*t78) + t77))
        sA_3 = t70*(t67*t87 - t67*(t72*(t49*(-kappa*t84 + (-315.0/16.0)) + theta*(t48*((245.0/16.0) - t60) - (105.0/32.0)*t85)) + t83))
        sC_0 = t64*(alpha*t89 + 2*t65 + 2*t66 + t89 - t90 + theta) + t68*t88
        sC_1 = t71*t90 + t76*t88
        sC_2 = t82*t88
        sC_3 = t87*t88
        K_0_0 = t8*t9*t91
        K_0_1 = t11*t12*t92
        K_0_2 = kappa*t15*t93
        K_1_0 = -t12*t91*(kappa*(kappa*(t22 + (-9.0/4.0)) + (-3.0/4.0)) + theta*(t19*(t23 + (-9.0/4.0)) + 3*t94))
        K_1_1 = -t14*t92*(kappa*(kappa*(-t25 + (-9.0/16.0)) + (-9.0/16.0)) + theta*(t19*(-t26 + (-9.0/16.0)) - t75))
        K_1_2 = -t29*t93*(kappa*(kappa*(-t11 + (-9.0/32.0)) + (-15.0/32.0)) + theta*(t19*(-t28 + (-9.0/32.0)) - (1.0/8.0)*t94))
        K_2_0 = -t14*t91*(kappa*(kappa*(kappa*(kappa*((75.0/4.0) - t36) + (-15.0/2.0)) + (-15.0/8.0)) + (-15.0/16.0)) + theta*(t19*(kappa*(kappa*((225.0/4.0) - t37) - 15) + (-15.0/8.0)) + theta*(t34*(kappa*((225.0/4.0) - t38) + (-15.0/2.0)) + theta*(t32*((75.0/4.0) - t37) - (15.0/2.0)*t78))))
        K_2_1 = -t29*t92*(kappa*(kappa*(kappa*(kappa*(t39 + (-75.0/16.0)) + (-15.0/8.0)) + (-45.0/32.0)) + (-75.0/64.0)) + theta*(t19*(kappa*(kappa*(t40 + (-225.0/16.0)) + (-15.0/4.0)) + (-45.0/32.0)) + theta*(t34*(kappa*(t41 + (-225.0/16.0)) + (-15.0/8.0)) + theta*(t32*(t40 + (-75.0/16.0)) + ((45.0/8.0))*t78))))
        K_2_2 = -t44*t93*(kappa*(kappa*(kappa*(kappa*(-t42 + (-25.0/32.0)) + (-15.0/16.0)) + (-75.0/64.0)) + (-175.0/128.0)) + theta*(t19*(kappa*(kappa*(-t43 + (-75.0/32.0)) + (-15.0/8.0)) + (-75.0/64.0)) + theta*(t34*(kappa*(-t39 + (-75.0/32.0)) + (-15.0/16.0)) + theta*(t32*(-t43 + (-25.0/32.0)) - t81))))
        K_3_0 = -t29*t91*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t50 + (-245.0/4.0)) + (315.0/4.0)) + (-175.0/8.0)) + (-35.0/8.0)) + (-63.0/32.0)) + (-35.0/32.0)) + theta*(t19*(kappa*(kappa*(kappa*(kappa*(t51 + (-1225.0/4.0)) + 315) + (-525.0/8.0)) + (-35.0/4.0)) + (-63.0/32.0)) + theta*(t34*(kappa*(kappa*(kappa*(t52 + (-1225.0/2.0)) + (945.0/2.0)) + (-525.0/8.0)) + (-35.0/8.0)) + theta*(t32*(kappa*(kappa*(t53 + (-1225.0/2.0)) + 315) + (-175.0/8.0)) + theta*(t49*(kappa*(t52 + (-1225.0/4.0)) + (315.0/4.0)) + theta*(t48*(t51 + (-245.0/4.0)) + 14*t85))))))
        K_3_1 = -t44*t92*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((735.0/16.0) - t55) + (-315.0/16.0)) + (-175.0/32.0)) + (-105.0/32.0)) + (-315.0/128.0)) + (-245.0/128.0)) + theta*(t19*(kappa*(kappa*(kappa*(kappa*((3675.0/16.0) - t56) + (-315.0/4.0)) + (-525.0/32.0)) + (-105.0/16.0)) + (-315.0/128.0)) + theta*(t34*(kappa*(kappa*(kappa*((3675.0/8.0) - t57) + (-945.0/8.0)) + (-525.0/32.0)) + (-105.0/32.0)) + theta*(t32*(kappa*(kappa*((3675.0/8.0) - t58) + (-315.0/4.0)) + (-175.0/32.0)) + theta*(t49*(kappa*((3675.0/16.0) - t57) + (-315.0/16.0)) + theta*(t48*((735.0/16.0) - t56) - (35.0/2.0)*t85))))))
        K_3_2 = -t59*t93*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t60 + (-245.0/32.0)) + (-105.0/32.0)) + (-175.0/64.0)) + (-175.0/64.0)) + (-735.0/256.0)) + (-735.0/256.0)) + theta*(t19*(kappa*(kappa*(kappa*(kappa*(t61 + (-1225.0/32.0)) + (-105.0/8.0)) + (-525.0/64.0)) + (-175.0/32.0)) + (-735.0/256.0)) + theta*(t34*(kappa*(kappa*(kappa*(t62 + (-1225.0/16.0)) + (-315.0/16.0)) + (-525.0/64.0)) + (-175.0/64.0)) + theta*(t32*(kappa*(kappa*(t63 + (-1225.0/16.0)) + (-105.0/8.0)) + (-175.0/64.0)) + theta*(t49*(kappa*(t62 + (-1225.0/32.0)) + (-105.0/32.0)) + theta*(t48*(t61 + (-245.0/32.0)) + ((35.0/4.0))*t85))))))
        G_0_0 = -t16*(t97*(t96*((57.0/2.0) - t95) + (-133.0/4.0)) + t97*(t96*(t95 + (3.0/2.0)) + (-3.0/4.0)))
        G_0_1 = -t16*(t99*(t96*(-t98 + (-21.0/8.0)) + (-9.0/16.0)) + t99*(t96*(t98 + (-75.0/8.0)) + (233.0/16.0)))
        G_0_2 = -t16*(t101*(t96*(-t100 + (-13.0/16.0)) + (-15.0/32.0)) + t101*(t96*(t100 + (-31.0/16.0)) + (119.0/32.0)))
        G_1_0 = -t16*(t99*(t96*(t96*(t96*(90 - t102) - 30) + (-15.0/4.0)) + (-15.0/16.0)) + t99*(t96*(t96*(t96*(t102 - 410) + 702) + (-1953.0/4.0)) + (2287.0/16.0))) - t35
        G_1_1 = -t16*(t101*(t96*(t96*(t96*((765.0/2.0) - t103) + (-1641.0/2.0)) + (12825.0/16.0)) + (-25509.0/64.0)) + t101*(t96*(t96*(t96*(t103 + (15.0/2.0)) + (-15.0/2.0)) + (-45.0/16.0)) + (-75.0/64.0)))
        G_1_2 = -t16*(t105*(t96*(t96*(t96*(-t104 + (-55.0/4.0)) + (-15.0/4.0)) + (-75.0/32.0)) + (-175.0/128.0)) + t105*(t96*(t96*(t96*(t104 + (-305.0/4.0)) + (783.0/4.0)) + (-7821.0/32.0)) + (21615.0/128.0)))
        G_2_0 = -t16*(t101*(t96*(t96*(t96*(t96*(t96*(3976 - t106) - 8844) + 9043) + (-9677.0/2.0)) + (18987.0/16.0)) + (-2341.0/32.0)) + t101*(t96*(t96*(t96*(t96*(t96*(t106 - 1512) + 1260) - 175) + (-35.0/2.0)) + (-63.0/16.0)) + (-35.0/32.0)))
        G_2_1 = -t16*(t105*(t96*(t96*(t96*(t96*(t96*(910 - t107) - 315) + (-175.0/4.0)) + (-105.0/8.0)) + (-315.0/64.0)) + (-245.0/128.0)) + t105*(t96*(t96*(t96*(t96*(t96*(t107 - 5950) + 15915) + (-84105.0/4.0)) + (127497.0/8.0)) + (-430125.0/64.0)) + (171045.0/128.0))) - t54
        G_2_2 = -t16*(t109*(t96*(t96*(t96*(t96*(t96*(3465 - t108) + (-21615.0/2.0)) + (139595.0/8.0)) + (-272481.0/16.0)) + (1292499.0/128.0)) + (-868505.0/256.0)) + t109*(t96*(t96*(t96*(t96*(t96*(t108 + 35) + (-105.0/2.0)) + (-175.0/8.0)) + (-175.0/16.0)) + (-735.0/128.0)) + (-735.0/256.0)))
        gA_0 = t70*(math.pi*chi*t111*t96 - t110*t96*((3.0/8.0) - (9.0/8.0)*alpha)) + 2
        gA_1 = t70*(t112*t114 - t114*(t96*(t96*(((15.0/8.0))*alpha + (15.0/8.0)) + (-15.0/2.0)) + (15.0/4.0)))
        gA_2 = t70*(math.pi*chi*t116*t117 - t110*t116*(t96*(t113*((175.0/8.0) - t115) + (-175.0/8.0)) + (35.0/4.0)))
        gB_0 = t111*t118*t96
        gB_1 = t112*t113*t118
        gB_2 = t116*t117*t118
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
        t2 = math.sqrt(theta)**3
        t3 = math.sqrt(math.pi)
        t4 = ((1.0/2.0))*omega + (1.0/2.0)
        t5 = chi0*t3*t4
        t6 = t5/t2
        t7 = kappa*t6
        t8 = ((1.0/2.0))*kappa
        t9 = 1/t1
        t10 = t6*t9
        t11 = ((1.0/8.0))*kappa
        t12 = (1.0/math.sqrt(t0)**3)
        t13 = t12*t6
        t14 = (1.0/math.sqrt(t0)**5)
        t15 = ((1.0/16.0))*t14
        t16 = (1.0/math.sqrt(t0)**7)
        t17 = ((5.0/128.0))*t16
        t18 = math.sqrt(2)*chi*t3
        t19 = t18*(alpha - 1)*(alpha + 1)
        t20 = 2*kappa
        t21 = kappa**2
        t22 = t21*theta
        t23 = 4*kappa
        t24 = 3*kappa
        t25 = 6*kappa
        t26 = kappa*theta
        t27 = ((3.0/4.0))*kappa
        t28 = ((3.0/2.0))*kappa
        t29 = t14*t6
        t30 = ((1.0/4.0))*kappa
        t31 = t16*t6
        t32 = ((3.0/64.0))*kappa
        t33 = ((3.0/32.0))*kappa
        t34 = (1.0/math.sqrt(t0)**9)
        t35 = t34*t6
        t36 = 12*kappa
        t37 = kappa**4
        t38 = t37*theta
        t39 = kappa**3
        t40 = 3*t19
        t41 = ((15.0/2.0))*kappa
        t42 = 30*kappa
        t43 = 45*kappa
        t44 = ((45.0/8.0))*kappa
        t45 = ((45.0/2.0))*kappa
        t46 = ((135.0/4.0))*kappa
        t47 = ((15.0/16.0))*kappa
        t48 = ((15.0/4.0))*kappa
        t49 = ((15.0/128.0))*kappa
        t50 = ((15.0/32.0))*kappa
        t51 = ((45.0/64.0))*kappa
        t52 = (1.0/math.sqrt(t0)**11)
        t53 = t52*t6
        t54 = 24*kappa
        t55 = 60*kappa
        t56 = kappa**6
        t57 = t56*theta
        t58 = kappa**5
        t59 = 14*kappa
        t60 = 84*kappa
        t61 = 210*kappa
        t62 = 280*kappa
        t63 = 6*t19
        t64 = ((35.0/2.0))*kappa
        t65 = 105*kappa
        t66 = ((525.0/2.0))*kappa
        t67 = 350*kappa
        t68 = ((35.0/4.0))*kappa
        t69 = ((105.0/2.0))*kappa
        t70 = ((525.0/4.0))*kappa
        t71 = 175*kappa
        t72 = ((35.0/32.0))*kappa
        t73 = ((105.0/16.0))*kappa
        t74 = ((525.0/32.0))*kappa
        t75 = ((175.0/8.0))*kappa
        t76 = (1.0/math.sqrt(t0)**13)
        t77 = t6*t76
        t78 = 5*kappa
        t79 = 40*kappa
        t80 = 140*kappa
        t81 = kappa**8
        t82 = kappa**7
        t83 = 180*kappa
        t84 = 630*kappa
        t85 = 1260*kappa
        t86 = 1575*kappa
        t87 = ((315.0/8.0))*kappa
        t88 = 315*kappa
        t89 = ((2205.0/2.0))*kappa
        t90 = 2205*kappa
        t91 = ((11025.0/4.0))*kappa
        t92 = 10*t19
        t93 = ((525.0/16.0))*kappa
        t94 = ((3675.0/4.0))*kappa
        t95 = ((3675.0/2.0))*kappa
        t96 = ((18375.0/8.0))*kappa
        t97 = (1.0/math.sqrt(t0)**15)
        t98 = ((1575.0/128.0))*kappa
        t99 = ((1575.0/16.0))*kappa
        t100 = ((11025.0/32.0))*kappa
        t101 = ((11025.0/16.0))*kappa
        t102 = ((55125.0/64.0))*kappa
        t103 = 1/theta
        t104 = chi*phi*theta
        t105 = alpha*t104
        t106 = math.pi*chi0*t103*t4**2
        t107 = -t8*theta - t8
        t108 = 4*phi
        t109 = t108/math.pi
        t110 = 2*t103
        t111 = theta**2
        t112 = ((3.0/4.0))*t39
        t113 = kappa*(t27 + (-9.0/4.0)) + (3.0/2.0)
        t114 = t112*theta
        t115 = kappa*t113 + theta*(t114 + t21*(t28 + (-9.0/4.0)))
        t116 = t21*(kappa*(kappa*((75.0/16.0) - t47) + (-15.0/2.0)) + (15.0/4.0))
        t117 = t58*theta
        t118 = ((45.0/16.0))*kappa
        t119 = t118 + (-75.0/16.0)
        t120 = ((15.0/16.0))*t117
        t121 = t116 + theta*(t39*(kappa*((75.0/8.0) - t118) + (-15.0/2.0)) + theta*(-t119*t37 - t120))
        t122 = t39*(kappa*(kappa*(kappa*(t72 + (-245.0/32.0)) + (315.0/16.0)) + (-175.0/8.0)) + (35.0/4.0))
        t123 = t73 + (-735.0/32.0)
        t124 = t82*theta
        t125 = ((35.0/8.0))*kappa
        t126 = ((35.0/32.0))*t124
        t127 = t122 + theta*(t37*(kappa*(kappa*(t125 + (-735.0/32.0)) + (315.0/8.0)) + (-175.0/8.0)) + theta*(t58*(kappa*t123 + (315.0/16.0)) + theta*(t126 + t56*(t125 + (-245.0/32.0)))))
        t128 = t37*(kappa*(kappa*(kappa*(kappa*((2835.0/256.0) - (315.0/256.0)*kappa) + (-315.0/8.0)) + (2205.0/32.0)) + (-945.0/16.0)) + (315.0/16.0))
        t129 = t98 + (-8505.0/128.0)
        t130 = kappa**9*theta
        t131 = ((1575.0/256.0))*kappa
        t132 = t128 + theta*(t58*(kappa*(kappa*(kappa*((2835.0/64.0) - t131) + (-945.0/8.0)) + (2205.0/16.0)) + (-945.0/16.0)) + theta*(t56*(kappa*(-kappa*t129 + (-945.0/8.0)) + (2205.0/32.0)) + theta*(t82*(kappa*((2835.0/64.0) - t98) + (-315.0/8.0)) + theta*(-(315.0/256.0)*t130 + t81*((2835.0/256.0) - t131)))))
        t133 = dmu0*t103
        t134 = dchi*phi**2*theta
        t135 = dgamma*phi/gamma
        t136 = t5*math.sqrt(theta)
        t137 = t2*t5
        t138 = t5*math.sqrt(theta)**5
        t139 = t5*math.sqrt(theta)**7
        t140 = t39*theta
        t141 = 6*alpha
        t142 = ((1.0/2.0))*alpha + (1.0/2.0)
        t143 = ((1.0/4.0))*t142
        t144 = ((3.0/2.0))*alpha
        t145 = ((1.0/8.0))*t142
        t146 = ((1.0/4.0))*alpha
        t147 = ((1.0/16.0))*t142
        t148 = ((3.0/32.0))*alpha
        t149 = ((1.0/32.0))*t142
        t150 = 60*alpha
        t151 = 45*alpha
        t152 = ((15.0/2.0))*alpha
        t153 = ((15.0/16.0))*alpha
        t154 = ((1.0/64.0))*t142
        t155 = 448*alpha
        t156 = 560*alpha
        t157 = 280*alpha
        t158 = 35*alpha
        t159 = ((1.0/128.0))*t142
        t160 = 2880*alpha
        t161 = 5040*alpha
        t162 = 4200*alpha
        t163 = 1575*alpha
        t164 = ((1.0/256.0))*t142
        t165 = math.pi*chi
        t166 = t142*(t144 - 3) + (3.0/2.0)
        t167 = t142*(t142*(15 - (15.0/4.0)*alpha) - 15) + (15.0/4.0)
        t168 = t142**2
        t169 = t165*t168
        t170 = ((35.0/4.0))*alpha
        t171 = t142**3
        t172 = t142*(t142*(t142*(t170 + (-105.0/2.0)) + (315.0/4.0)) + (-175.0/4.0)) + (35.0/4.0)
        t173 = t142**4
        t174 = t165*t173
        t175 = t142*(t142*(t142*(t142*((315.0/2.0) - (315.0/16.0)*alpha) - 315) + (2205.0/8.0)) + (-945.0/8.0)) + (315.0/16.0)
        t176 = t108*(chi + ((1.0/2.0))*dchi*phi)
        A_0_0 = t1*t7
        A_0_1 = -t10*t8
        A_0_2 = -t11*t13
        A_0_3 = -t15*t7
        A_0_4 = -t17*t7
        A_1_0 = -t10*(kappa*(kappa*(t20 + (-13.0/2.0)) + (11.0/2.0)) + theta*(kappa*(kappa*(t23 + (-17.0/2.0)) + 4) + t22*(t20 - 2))) - t19
        A_1_1 = -t13*(kappa*(kappa*((39.0/4.0) - t24) + (-41.0/4.0)) + theta*(kappa*(kappa*((69.0/4.0) - t25) - 17) + t26*(kappa*((15.0/2.0) - t24) - 6)))
        A_1_2 = -t29*(kappa*(kappa*(t27 + (-39.0/16.0)) + (49.0/16.0)) + theta*(kappa*(kappa*(t28 + (-87.0/16.0)) + 7) + t26*(kappa*(t27 - 3) + (9.0/2.0))))
        A_1_3 = -t31*(kappa*(kappa*(t11 + (-13.0/32.0)) + (19.0/32.0)) + theta*(kappa*(kappa*(t30 + (-35.0/32.0)) + (13.0/8.0)) + t26*(kappa*(t11 + (-11.0/16.0)) + (3.0/2.0))))
        A_1_4 = -t35*(kappa*(kappa*(t32 + (-39.0/256.0)) + (65.0/256.0)) + theta*(kappa*(kappa*(t33 + (-123.0/256.0)) + (25.0/32.0)) + t26*(kappa*(t32 + (-21.0/64.0)) + (15.0/16.0))))
        A_2_0 = -t13*(kappa*(kappa*(kappa*(kappa*((31.0/2.0) - t24) - 27) + (69.0/4.0)) + (-19.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*((99.0/2.0) - t36) - 66) + (123.0/4.0)) - 3) + theta*(t21*(kappa*(kappa*((111.0/2.0) - 18*kappa) - 51) + (27.0/2.0)) + theta*(t38*(3 - t24) + t39*(kappa*((49.0/2.0) - t36) - 12)))))
        A_2_1 = -t29*(kappa*(kappa*(kappa*(kappa*(t41 + (-155.0/4.0)) + (147.0/2.0)) + (-501.0/8.0)) + (359.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t42 + (-545.0/4.0)) + 231) + (-1437.0/8.0)) + 59) + theta*(kappa*(kappa*(kappa*(kappa*(t43 + (-705.0/4.0)) + (519.0/2.0)) + (-351.0/2.0)) + (99.0/2.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t42 + (-395.0/4.0)) + 120) + (-129.0/2.0)) + 12) + t22*(kappa*(kappa*(t41 - 20) + 18) - 6))))) - t40
        A_2_2 = -t31*(kappa*(kappa*(kappa*(kappa*((465.0/16.0) - t44) + (-477.0/8.0)) + (1971.0/32.0)) + (-2061.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*((1785.0/16.0) - t45) + (-891.0/4.0)) + (7209.0/32.0)) + (-927.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*((2565.0/16.0) - t46) + (-2469.0/8.0)) + (4851.0/16.0)) + (-303.0/2.0)) + theta*(kappa*(kappa*(kappa*(kappa*((1635.0/16.0) - t45) + (-375.0/2.0)) + (351.0/2.0)) - 84) + t26*(kappa*(kappa*(kappa*((195.0/8.0) - t44) - 42) + 36) - 15)))))
        A_2_3 = -t35*(kappa*(kappa*(kappa*(kappa*(t47 + (-155.0/32.0)) + (171.0/16.0)) + (-813.0/64.0)) + (1079.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t48 + (-645.0/32.0)) + (363.0/8.0)) + (-3513.0/64.0)) + (147.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t44 + (-1005.0/32.0)) + (1167.0/16.0)) - 90) + (987.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t48 + (-695.0/32.0)) + (105.0/2.0)) + (-1077.0/16.0)) + 47) + t26*(kappa*(kappa*(kappa*(t47 + (-45.0/8.0)) + (57.0/4.0)) + (-39.0/2.0)) + 15)))))
        A_2_4 = -t53*(kappa*(kappa*(kappa*(kappa*(t49 + (-155.0/256.0)) + (183.0/128.0)) + (-969.0/512.0)) + (1535.0/1024.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t50 + (-695.0/256.0)) + (429.0/64.0)) + (-4767.0/512.0)) + (955.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t51 + (-1155.0/256.0)) + (1551.0/128.0)) + (-4491.0/256.0)) + 15) + theta*(kappa*(kappa*(kappa*(kappa*(t50 + (-845.0/256.0)) + (315.0/32.0)) + (-63.0/4.0)) + (55.0/4.0)) + t26*(kappa*(kappa*(kappa*(t49 + (-115.0/128.0)) + 3) + (-45.0/8.0)) + (25.0/4.0))))))
        A_3_0 = -t29*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t23 + (-57.0/2.0)) + (153.0/2.0)) + (-375.0/4.0)) + (195.0/4.0)) + (-99.0/16.0)) + (-9.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t54 + (-293.0/2.0)) + 330) + (-1325.0/4.0)) + (275.0/2.0)) + (-219.0/16.0)) - 1) + theta*(t21*(kappa*(kappa*(kappa*(kappa*(t55 - 305) + 555) + (-1725.0/4.0)) + (515.0/4.0)) + (-15.0/2.0)) + theta*(t39*(kappa*(kappa*(kappa*(80*kappa - 325) + 450) + (-975.0/4.0)) + 40) + theta*(t37*(kappa*(kappa*(t55 + (-365.0/2.0)) + (345.0/2.0)) - 50) + theta*(t57*(t23 - 4) + t58*(kappa*(t54 + (-97.0/2.0)) + 24)))))))
        A_3_1 = -t31*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((399.0/4.0) - t59) + (-1119.0/4.0)) + (3121.0/8.0)) + (-2229.0/8.0)) + (2901.0/32.0)) + (-241.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2149.0/4.0) - t60) - 1356) + (13701.0/8.0)) + (-4465.0/4.0)) + (10635.0/32.0)) + (-201.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(1190 - t61) + (-5325.0/2.0)) + (23865.0/8.0)) + (-13765.0/8.0)) + (7179.0/16.0)) + (-57.0/2.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2765.0/2.0) - t62) - 2685) + (20695.0/8.0)) - 1255) + 261) - 12) + theta*(t21*(kappa*(kappa*(kappa*(kappa*((3535.0/4.0) - t61) + (-5775.0/4.0)) + (4545.0/4.0)) - 420) + 54) + theta*(t38*(kappa*(kappa*((77.0/2.0) - t59) - 36) + 12) + t39*(kappa*(kappa*(kappa*((1169.0/4.0) - t60) - 381) + 222) - 48)))))))
        A_3_2 = -t35*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t64 + (-1995.0/16.0)) + (5835.0/16.0)) + (-18085.0/32.0)) + (15849.0/32.0)) + (-30537.0/128.0)) + (6949.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t65 + (-11235.0/16.0)) + (7785.0/4.0)) + (-92235.0/32.0)) + (38865.0/16.0)) + (-144765.0/128.0)) + (3987.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t66 + (-13125.0/8.0)) + (34245.0/8.0)) + (-192075.0/32.0)) + (153945.0/32.0)) + (-68409.0/32.0)) + (7197.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t67 + (-16275.0/8.0)) + (19815.0/4.0)) + (-207825.0/32.0)) + (9735.0/2.0)) + (-16179.0/8.0)) + 394) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t66 + (-22575.0/16.0)) + (50715.0/16.0)) + (-30525.0/8.0)) + (5205.0/2.0)) - 972) + 165) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t65 + (-8295.0/16.0)) + (2115.0/2.0)) + (-4545.0/4.0)) + 672) - 207) + 24) + t22*(kappa*(kappa*(kappa*(kappa*(t64 + (-315.0/4.0)) + (285.0/2.0)) - 130) + 60) - 12))))))) - t63
        A_3_3 = -t53*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1995.0/32.0) - t68) + (-6075.0/32.0)) + (20565.0/64.0)) + (-20937.0/64.0)) + (51561.0/256.0)) + (-17941.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((11725.0/32.0) - t69) + (-4395.0/4.0)) + (117565.0/64.0)) + (-59245.0/32.0)) + (289347.0/256.0)) + (-24991.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((7175.0/8.0) - t70) + (-42285.0/16.0)) + (278625.0/64.0)) + (-277225.0/64.0)) + (334821.0/128.0)) + (-28617.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((18725.0/16.0) - t71) + (-27045.0/8.0)) + (349975.0/64.0)) + (-42805.0/8.0)) + (50913.0/16.0)) + (-4293.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((27475.0/32.0) - t70) + (-77595.0/32.0)) + (122675.0/32.0)) + (-14665.0/4.0)) + (17061.0/8.0)) + (-1405.0/2.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((10745.0/32.0) - t69) + (-7395.0/8.0)) + (11355.0/8.0)) - 1313) + (1473.0/2.0)) - 234) + t26*(kappa*(kappa*(kappa*(kappa*(kappa*((875.0/16.0) - t68) + (-585.0/4.0)) + (865.0/4.0)) - 190) + 99) - 28)))))))
        A_3_4 = -t77*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t72 + (-1995.0/256.0)) + (6315.0/256.0)) + (-23045.0/512.0)) + (26409.0/512.0)) + (-77577.0/2048.0)) + (35205.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t73 + (-12215.0/256.0)) + (9795.0/64.0)) + (-144495.0/512.0)) + (83465.0/256.0)) + (-493833.0/2048.0)) + (7035.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t74 + (-15575.0/128.0)) + (50745.0/128.0)) + (-378975.0/512.0)) + (442505.0/512.0)) + (-41241.0/64.0)) + (37935.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t75 + (-21175.0/128.0)) + (35115.0/64.0)) + (-532725.0/512.0)) + (4925.0/4.0)) + (-59469.0/64.0)) + (3445.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t74 + (-32375.0/256.0)) + (109515.0/256.0)) + (-26475.0/32.0)) + (15955.0/16.0)) + (-6117.0/8.0)) + (5775.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t73 + (-13195.0/256.0)) + (1425.0/8.0)) + (-11295.0/32.0)) + 437) + (-5505.0/16.0)) + 165) + t26*(kappa*(kappa*(kappa*(kappa*(kappa*(t72 + (-35.0/4.0)) + (495.0/16.0)) + (-505.0/8.0)) + (325.0/4.0)) + (-135.0/2.0)) + 35)))))))
        A_4_0 = -t31*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((91.0/2.0) - t78) - 166) + (1225.0/4.0)) + (-2345.0/8.0)) + (2065.0/16.0)) + (-119.0/8.0)) + (-43.0/32.0)) + (-35.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((647.0/2.0) - t79) - 1036) + (6615.0/4.0)) + (-2695.0/2.0)) + (7945.0/16.0)) + (-189.0/4.0)) + (-113.0/32.0)) + (-5.0/8.0)) + theta*(t21*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1981.0/2.0) - t80) - 2730) + 3675) + (-9835.0/4.0)) + (11445.0/16.0)) + (-399.0/8.0)) + (-35.0/16.0)) + theta*(t39*(kappa*(kappa*(kappa*(kappa*(kappa*((3395.0/2.0) - t62) - 3920) + (8575.0/2.0)) + (-4445.0/2.0)) + (7315.0/16.0)) + (-35.0/2.0)) + theta*(t37*(kappa*(kappa*(kappa*(kappa*((3535.0/2.0) - t67) - 3290) + (11025.0/4.0)) + (-7945.0/8.0)) + (875.0/8.0)) + theta*(t58*(kappa*(kappa*(kappa*((2261.0/2.0) - t62) - 1596) + (3675.0/4.0)) - 175) + theta*(t56*(kappa*(kappa*((847.0/2.0) - t80) - 406) + (245.0/2.0)) + theta*(t81*theta*(5 - t78) + t82*(kappa*((161.0/2.0) - t79) - 40)))))))))
        A_4_1 = -t35*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t45 + (-819.0/4.0)) + 767) + (-12165.0/8.0)) + (27225.0/16.0)) + (-33585.0/32.0)) + (4971.0/16.0)) + (-1593.0/64.0)) + (-405.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t83 + (-5985.0/4.0)) + 5114) + (-74045.0/8.0)) + (37905.0/4.0)) + (-171655.0/32.0)) + (11675.0/8.0)) + (-6861.0/64.0)) + (-25.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t84 + (-18963.0/4.0)) + 14637) + (-95585.0/4.0)) + (176295.0/8.0)) + (-358455.0/32.0)) + (43487.0/16.0)) + (-1401.0/8.0)) + (-135.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t85 + (-33957.0/4.0)) + 23380) + (-135555.0/4.0)) + (110145.0/4.0)) + (-389285.0/32.0)) + (5001.0/2.0)) + (-2085.0/16.0)) - 5) + theta*(t21*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t86 + (-37485.0/4.0)) + 22645) + (-228025.0/8.0)) + (315945.0/16.0)) + (-57475.0/8.0)) + (4525.0/4.0)) + (-75.0/2.0)) + theta*(t39*(kappa*(kappa*(kappa*(kappa*(kappa*(t85 + (-26019.0/4.0)) + 13482) + (-114065.0/8.0)) + 7980) + (-8625.0/4.0)) + 200) + theta*(t37*(kappa*(kappa*(kappa*(kappa*(t84 + (-11025.0/4.0)) + 4739) - 3990) + (3255.0/2.0)) - 250) + theta*(t57*(kappa*(kappa*(t45 - 63) + 60) - 20) + t58*(kappa*(kappa*(kappa*(t83 + (-2583.0/4.0)) + 872) + (-1055.0/2.0)) + 120)))))))))
        A_4_2 = -t53*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((5733.0/16.0) - t87) + (-5509.0/4.0)) + (93135.0/32.0)) + (-235335.0/64.0)) + (359935.0/128.0)) + (-79377.0/64.0)) + (69171.0/256.0)) + (-16445.0/1024.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((43029.0/16.0) - t88) + (-19481.0/2.0)) + (623805.0/32.0)) + (-375045.0/16.0)) + (2193355.0/128.0)) + (-232023.0/32.0)) + (388533.0/256.0)) + (-5525.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((140679.0/16.0) - t89) + (-119427.0/4.0)) + (112455.0/2.0)) + (-2042565.0/32.0)) + (5654055.0/128.0)) + (-1134441.0/64.0)) + (450129.0/128.0)) + (-375.0/2.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((261513.0/16.0) - t90) - 51716) + (1454565.0/16.0)) + (-1542555.0/16.0)) + (7975785.0/128.0)) + (-372963.0/16.0)) + (17139.0/4.0)) + (-835.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((302085.0/16.0) - t91) + (-220955.0/4.0)) + (2870175.0/32.0)) + (-5606055.0/64.0)) + (3318375.0/64.0)) - 17595) + (23025.0/8.0)) + (-475.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((221823.0/16.0) - t90) + (-74277.0/2.0)) + (1757385.0/32.0)) + (-387135.0/8.0)) + 25455) - 7470) + (1995.0/2.0)) - 30) + theta*(t21*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((100989.0/16.0) - t89) + (-61117.0/4.0)) + (322665.0/16.0)) - 15540) + (13805.0/2.0)) - 1590) + 135) + theta*(t38*(kappa*(kappa*(kappa*(kappa*((1449.0/8.0) - t87) - 336) + 315) - 150) + 30) + t39*(kappa*(kappa*(kappa*(kappa*(kappa*((26019.0/16.0) - t88) - 3493) + 3990) - 2550) + 865) - 120)))))))))
        A_4_3 = -t77*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t93 + (-9555.0/32.0)) + (9415.0/8.0)) + (-168525.0/64.0)) + (470025.0/128.0)) + (-841025.0/256.0)) + (237955.0/128.0)) + (-318865.0/512.0)) + (212715.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t66 + (-73605.0/32.0)) + (35105.0/4.0)) + (-1222025.0/64.0)) + (831525.0/32.0)) + (-5825075.0/256.0)) + (808455.0/64.0)) + (-2129705.0/512.0)) + (43665.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t94 + (-247695.0/32.0)) + (228165.0/8.0)) + (-1924475.0/32.0)) + (5091975.0/64.0)) + (-17382075.0/256.0)) + (4712055.0/128.0)) + (-1517815.0/128.0)) + (243645.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t95 + (-475545.0/32.0)) + (105455.0/2.0)) + (-3434655.0/32.0)) + (4395545.0/32.0)) + (-29080425.0/256.0)) + (478105.0/8.0)) + (-2393685.0/128.0)) + (46585.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t96 + (-569625.0/32.0)) + (484925.0/8.0)) + (-7586425.0/64.0)) + (18664345.0/128.0)) + (-3710025.0/32.0)) + (1876265.0/32.0)) + (-564045.0/32.0)) + (42025.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t95 + (-435855.0/32.0)) + (177345.0/4.0)) + (-5298125.0/64.0)) + (776405.0/8.0)) + (-2347425.0/32.0)) + (70285.0/2.0)) + (-79695.0/8.0)) + 1380) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t94 + (-208005.0/32.0)) + (161035.0/8.0)) + (-569625.0/16.0)) + (628915.0/16.0)) + (-222125.0/8.0)) + (24585.0/2.0)) - 3170) + 385) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t66 + (-56595.0/32.0)) + 5180) + (-137375.0/16.0)) + (17545.0/2.0)) + (-22525.0/4.0)) + 2200) - 475) + 40) + t22*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t93 - 210) + (1155.0/2.0)) + (-3535.0/4.0)) + (1625.0/2.0)) - 450) + 140) - 20))))))))) - t92
        A_4_4 = -t6*t97*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((28665.0/256.0) - t98) + (-28945.0/64.0)) + (545475.0/512.0)) + (-1653075.0/1024.0)) + (3345675.0/2048.0)) + (-1132605.0/1024.0)) + (1987815.0/4096.0)) + (-2073425.0/16384.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((226485.0/256.0) - t99) + (-113225.0/32.0)) + (4232725.0/512.0)) + (-3184725.0/256.0)) + (25629275.0/2048.0)) + (-4315735.0/512.0)) + (15080925.0/4096.0)) + (-979275.0/1024.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((782775.0/256.0) - t100) + (-774375.0/64.0)) + (3585575.0/128.0)) + (-21410025.0/512.0)) + (85541775.0/2048.0)) + (-28627525.0/1024.0)) + (24871275.0/2048.0)) + (-401625.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1545705.0/256.0) - t101) + (-188965.0/8.0)) + (13855485.0/256.0)) + (-20490015.0/256.0)) + (162335225.0/2048.0)) + (-13475805.0/256.0)) + (2906115.0/128.0)) + (-23315.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1907325.0/256.0) - t102) + (-1842575.0/64.0)) + (33382475.0/512.0)) + (-97641075.0/1024.0)) + (95680125.0/1024.0)) + (-1965825.0/32.0)) + 26250) + (-427325.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1506015.0/256.0) - t101) + (-717885.0/32.0)) + (25667425.0/512.0)) + (-9259425.0/128.0)) + (2238225.0/32.0)) + (-181515.0/4.0)) + (612465.0/32.0)) + (-38475.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((743085.0/256.0) - t100) + (-698425.0/64.0)) + (6148275.0/256.0)) + (-545475.0/16.0)) + (518275.0/16.0)) + (-165045.0/8.0)) + (136575.0/16.0)) - 2100) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((209475.0/256.0) - t99) + (-48475.0/16.0)) + (104825.0/16.0)) + (-18225.0/2.0)) + (135275.0/16.0)) + (-10475.0/2.0)) + 2100) - 500) + t26*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((12915.0/128.0) - t98) + (-735.0/2.0)) + (3115.0/4.0)) + (-8445.0/8.0)) + (7575.0/8.0)) - 560) + 210) - 45)))))))))
        sB_0 = -t103
        sB_1 = 0.0
        sB_2 = 0.0
        sB_3 = 0.0
        sB_4 = 0.0
        sA_0 = t103*(t104 + t105 + theta - 1) + t109*(t106*t107 + t106*t8)
        sA_1 = t109*(t106*t115 - t106*(kappa*t113 - t111*t112)) + t110
        sA_2 = t109*(t106*t121 - t106*(t111*(((15.0/8.0))*t117 + t119*t37) + t116))
        sA_3 = t109*(t106*t127 - t106*(t111*(t58*(-kappa*t123 + (-315.0/16.0)) + theta*(-(105.0/32.0)*t124 + t56*((245.0/16.0) - t68))) + t122))
        sA_4 = t109*(t106*t132 - t106*(t111*(t56*(kappa*(kappa*t129 + (945.0/8.0)) + (-2205.0/32.0)) + theta*(t82*(kappa*(((1575.0/64.0))*kappa + (-2835.0/32.0)) + (315.0/4.0)) + theta*(((315.0/64.0))*t130 + t81*(((4725.0/256.0))*kappa + (-8505.0/256.0))))) + t128))
        sC_0 = t103*(alpha*t134 + 2*t104 + 2*t105 + t134 - t135 + theta) + t107*t133
        sC_1 = t110*t135 + t115*t133
        sC_2 = t121*t133
        sC_3 = t127*t133
        sC_4 = t132*t133
        K_0_0 = t136*t8*t9
        K_0_1 = t11*t12*t137
        K_0_2 = kappa*t138*t15
        K_0_3 = kappa*t139*t17
        K_1_0 = -t12*t136*(kappa*(kappa*(t24 + (-9.0/4.0)) + (-3.0/4.0)) + theta*(3*t140 + t21*(t25 + (-9.0/4.0))))
        K_1_1 = -t137*t14*(kappa*(kappa*(-t27 + (-9.0/16.0)) + (-9.0/16.0)) + theta*(-t114 + t21*(-t28 + (-9.0/16.0))))
        K_1_2 = -t138*t16*(kappa*(kappa*(-t11 + (-9.0/32.0)) + (-15.0/32.0)) + theta*(-(1.0/8.0)*t140 + t21*(-t30 + (-9.0/32.0))))
        K_1_3 = -t139*t34*(kappa*(kappa*(-t32 + (-45.0/256.0)) + (-105.0/256.0)) + theta*(-(3.0/64.0)*t140 + t21*(-t33 + (-45.0/256.0))))
        K_2_0 = -t136*t14*(kappa*(kappa*(kappa*(kappa*((75.0/4.0) - t41) + (-15.0/2.0)) + (-15.0/8.0)) + (-15.0/16.0)) + theta*(t21*(kappa*(kappa*((225.0/4.0) - t42) - 15) + (-15.0/8.0)) + theta*(t39*(kappa*((225.0/4.0) - t43) + (-15.0/2.0)) + theta*(-(15.0/2.0)*t117 + t37*((75.0/4.0) - t42)))))
        K_2_1 = -t137*t16*(kappa*(kappa*(kappa*(kappa*(t44 + (-75.0/16.0)) + (-15.0/8.0)) + (-45.0/32.0)) + (-75.0/64.0)) + theta*(t21*(kappa*(kappa*(t45 + (-225.0/16.0)) + (-15.0/4.0)) + (-45.0/32.0)) + theta*(t39*(kappa*(t46 + (-225.0/16.0)) + (-15.0/8.0)) + theta*(((45.0/8.0))*t117 + t37*(t45 + (-75.0/16.0))))))
        K_2_2 = -t138*t34*(kappa*(kappa*(kappa*(kappa*(-t47 + (-25.0/32.0)) + (-15.0/16.0)) + (-75.0/64.0)) + (-175.0/128.0)) + theta*(t21*(kappa*(kappa*(-t48 + (-75.0/32.0)) + (-15.0/8.0)) + (-75.0/64.0)) + theta*(t39*(kappa*(-t44 + (-75.0/32.0)) + (-15.0/16.0)) + theta*(-t120 + t37*(-t48 + (-25.0/32.0))))))
        K_2_3 = -t139*t52*(kappa*(kappa*(kappa*(kappa*(-t49 + (-75.0/256.0)) + (-75.0/128.0)) + (-525.0/512.0)) + (-1575.0/1024.0)) + theta*(t21*(kappa*(kappa*(-t50 + (-225.0/256.0)) + (-75.0/64.0)) + (-525.0/512.0)) + theta*(t39*(kappa*(-t51 + (-225.0/256.0)) + (-75.0/128.0)) + theta*(-(15.0/128.0)*t117 + t37*(-t50 + (-75.0/256.0))))))
        K_3_0 = -t136*t16*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t59 + (-245.0/4.0)) + (315.0/4.0)) + (-175.0/8.0)) + (-35.0/8.0)) + (-63.0/32.0)) + (-35.0/32.0)) + theta*(t21*(kappa*(kappa*(kappa*(kappa*(t60 + (-1225.0/4.0)) + 315) + (-525.0/8.0)) + (-35.0/4.0)) + (-63.0/32.0)) + theta*(t39*(kappa*(kappa*(kappa*(t61 + (-1225.0/2.0)) + (945.0/2.0)) + (-525.0/8.0)) + (-35.0/8.0)) + theta*(t37*(kappa*(kappa*(t62 + (-1225.0/2.0)) + 315) + (-175.0/8.0)) + theta*(t58*(kappa*(t61 + (-1225.0/4.0)) + (315.0/4.0)) + theta*(14*t124 + t56*(t60 + (-245.0/4.0))))))))
        K_3_1 = -t137*t34*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((735.0/16.0) - t64) + (-315.0/16.0)) + (-175.0/32.0)) + (-105.0/32.0)) + (-315.0/128.0)) + (-245.0/128.0)) + theta*(t21*(kappa*(kappa*(kappa*(kappa*((3675.0/16.0) - t65) + (-315.0/4.0)) + (-525.0/32.0)) + (-105.0/16.0)) + (-315.0/128.0)) + theta*(t39*(kappa*(kappa*(kappa*((3675.0/8.0) - t66) + (-945.0/8.0)) + (-525.0/32.0)) + (-105.0/32.0)) + theta*(t37*(kappa*(kappa*((3675.0/8.0) - t67) + (-315.0/4.0)) + (-175.0/32.0)) + theta*(t58*(kappa*((3675.0/16.0) - t66) + (-315.0/16.0)) + theta*(-(35.0/2.0)*t124 + t56*((735.0/16.0) - t65)))))))
        K_3_2 = -t138*t52*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t68 + (-245.0/32.0)) + (-105.0/32.0)) + (-175.0/64.0)) + (-175.0/64.0)) + (-735.0/256.0)) + (-735.0/256.0)) + theta*(t21*(kappa*(kappa*(kappa*(kappa*(t69 + (-1225.0/32.0)) + (-105.0/8.0)) + (-525.0/64.0)) + (-175.0/32.0)) + (-735.0/256.0)) + theta*(t39*(kappa*(kappa*(kappa*(t70 + (-1225.0/16.0)) + (-315.0/16.0)) + (-525.0/64.0)) + (-175.0/64.0)) + theta*(t37*(kappa*(kappa*(t71 + (-1225.0/16.0)) + (-105.0/8.0)) + (-175.0/64.0)) + theta*(t58*(kappa*(t70 + (-1225.0/32.0)) + (-105.0/32.0)) + theta*(((35.0/4.0))*t124 + t56*(t69 + (-245.0/32.0))))))))
        K_3_3 = -t139*t76*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(-t72 + (-245.0/256.0)) + (-315.0/256.0)) + (-875.0/512.0)) + (-1225.0/512.0)) + (-6615.0/2048.0)) + (-8085.0/2048.0)) + theta*(t21*(kappa*(kappa*(kappa*(kappa*(-t73 + (-1225.0/256.0)) + (-315.0/64.0)) + (-2625.0/512.0)) + (-1225.0/256.0)) + (-6615.0/2048.0)) + theta*(t39*(kappa*(kappa*(kappa*(-t74 + (-1225.0/128.0)) + (-945.0/128.0)) + (-2625.0/512.0)) + (-1225.0/512.0)) + theta*(t37*(kappa*(kappa*(-t75 + (-1225.0/128.0)) + (-315.0/64.0)) + (-875.0/512.0)) + theta*(t58*(kappa*(-t74 + (-1225.0/256.0)) + (-315.0/256.0)) + theta*(-t126 + t56*(-t73 + (-245.0/256.0))))))))
        K_4_0 = -t136*t34*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((567.0/4.0) - t45) - 315) + (2205.0/8.0)) + (-945.0/16.0)) + (-315.0/32.0)) + (-63.0/16.0)) + (-135.0/64.0)) + (-315.0/256.0)) + theta*(t21*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((3969.0/4.0) - t83) - 1890) + (11025.0/8.0)) + (-945.0/4.0)) + (-945.0/32.0)) + (-63.0/8.0)) + (-135.0/64.0)) + theta*(t39*(kappa*(kappa*(kappa*(kappa*(kappa*((11907.0/4.0) - t84) - 4725) + (11025.0/4.0)) + (-2835.0/8.0)) + (-945.0/32.0)) + (-63.0/16.0)) + theta*(t37*(kappa*(kappa*(kappa*(kappa*((19845.0/4.0) - t85) - 6300) + (11025.0/4.0)) + (-945.0/4.0)) + (-315.0/32.0)) + theta*(t58*(kappa*(kappa*(kappa*((19845.0/4.0) - t86) - 4725) + (11025.0/8.0)) + (-945.0/16.0)) + theta*(t56*(kappa*(kappa*((11907.0/4.0) - t85) - 1890) + (2205.0/8.0)) + theta*(t82*(kappa*((3969.0/4.0) - t84) - 315) + theta*(-(45.0/2.0)*t130 + t81*((567.0/4.0) - t83)))))))))
        K_4_1 = -t137*t52*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t87 + (-2835.0/16.0)) + (945.0/4.0)) + (-2205.0/32.0)) + (-945.0/64.0)) + (-945.0/128.0)) + (-315.0/64.0)) + (-945.0/256.0)) + (-2835.0/1024.0)) + theta*(t21*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t88 + (-19845.0/16.0)) + (2835.0/2.0)) + (-11025.0/32.0)) + (-945.0/16.0)) + (-2835.0/128.0)) + (-315.0/32.0)) + (-945.0/256.0)) + theta*(t39*(kappa*(kappa*(kappa*(kappa*(kappa*(t89 + (-59535.0/16.0)) + (14175.0/4.0)) + (-11025.0/16.0)) + (-2835.0/32.0)) + (-2835.0/128.0)) + (-315.0/64.0)) + theta*(t37*(kappa*(kappa*(kappa*(kappa*(t90 + (-99225.0/16.0)) + 4725) + (-11025.0/16.0)) + (-945.0/16.0)) + (-945.0/128.0)) + theta*(t58*(kappa*(kappa*(kappa*(t91 + (-99225.0/16.0)) + (14175.0/4.0)) + (-11025.0/32.0)) + (-945.0/64.0)) + theta*(t56*(kappa*(kappa*(t90 + (-59535.0/16.0)) + (2835.0/2.0)) + (-2205.0/32.0)) + theta*(t82*(kappa*(t89 + (-19845.0/16.0)) + (945.0/4.0)) + theta*(((315.0/8.0))*t130 + t81*(t88 + (-2835.0/16.0))))))))))
        K_4_2 = -t138*t76*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2835.0/32.0) - t93) + (-315.0/8.0)) + (-735.0/64.0)) + (-945.0/128.0)) + (-1575.0/256.0)) + (-735.0/128.0)) + (-2835.0/512.0)) + (-10395.0/2048.0)) + theta*(t21*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((19845.0/32.0) - t66) + (-945.0/4.0)) + (-3675.0/64.0)) + (-945.0/32.0)) + (-4725.0/256.0)) + (-735.0/64.0)) + (-2835.0/512.0)) + theta*(t39*(kappa*(kappa*(kappa*(kappa*(kappa*((59535.0/32.0) - t94) + (-4725.0/8.0)) + (-3675.0/32.0)) + (-2835.0/64.0)) + (-4725.0/256.0)) + (-735.0/128.0)) + theta*(t37*(kappa*(kappa*(kappa*(kappa*((99225.0/32.0) - t95) + (-1575.0/2.0)) + (-3675.0/32.0)) + (-945.0/32.0)) + (-1575.0/256.0)) + theta*(t58*(kappa*(kappa*(kappa*((99225.0/32.0) - t96) + (-4725.0/8.0)) + (-3675.0/64.0)) + (-945.0/128.0)) + theta*(t56*(kappa*(kappa*((59535.0/32.0) - t95) + (-945.0/4.0)) + (-735.0/64.0)) + theta*(t82*(kappa*((19845.0/32.0) - t94) + (-315.0/8.0)) + theta*(-(525.0/16.0)*t130 + t81*((2835.0/32.0) - t66)))))))))
        K_4_3 = -t139*t97*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t98 + (-2835.0/256.0)) + (-315.0/64.0)) + (-2205.0/512.0)) + (-4725.0/1024.0)) + (-11025.0/2048.0)) + (-6615.0/1024.0)) + (-31185.0/4096.0)) + (-135135.0/16384.0)) + theta*(t21*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t99 + (-19845.0/256.0)) + (-945.0/32.0)) + (-11025.0/512.0)) + (-4725.0/256.0)) + (-33075.0/2048.0)) + (-6615.0/512.0)) + (-31185.0/4096.0)) + theta*(t39*(kappa*(kappa*(kappa*(kappa*(kappa*(t100 + (-59535.0/256.0)) + (-4725.0/64.0)) + (-11025.0/256.0)) + (-14175.0/512.0)) + (-33075.0/2048.0)) + (-6615.0/1024.0)) + theta*(t37*(kappa*(kappa*(kappa*(kappa*(t101 + (-99225.0/256.0)) + (-1575.0/16.0)) + (-11025.0/256.0)) + (-4725.0/256.0)) + (-11025.0/2048.0)) + theta*(t58*(kappa*(kappa*(kappa*(t102 + (-99225.0/256.0)) + (-4725.0/64.0)) + (-11025.0/512.0)) + (-4725.0/1024.0)) + theta*(t56*(kappa*(kappa*(t101 + (-59535.0/256.0)) + (-945.0/32.0)) + (-2205.0/512.0)) + theta*(t82*(kappa*(t100 + (-19845.0/256.0)) + (-315.0/64.0)) + theta*(((1575.0/128.0))*t130 + t81*(t99 + (-2835.0/256.0))))))))))
        G_0_0 = -t18*(t143*(t142*((57.0/2.0) - t141) + (-133.0/4.0)) + t143*(t142*(t141 + (3.0/2.0)) + (-3.0/4.0)))
        G_0_1 = -t18*(t145*(t142*(-t144 + (-21.0/8.0)) + (-9.0/16.0)) + t145*(t142*(t144 + (-75.0/8.0)) + (233.0/16.0)))
        G_0_2 = -t18*(t147*(t142*(-t146 + (-13.0/16.0)) + (-15.0/32.0)) + t147*(t142*(t146 + (-31.0/16.0)) + (119.0/32.0)))
        G_0_3 = -t18*(t149*(t142*(-t148 + (-57.0/128.0)) + (-105.0/256.0)) + t149*(t142*(t148 + (-111.0/128.0)) + (505.0/256.0)))
        G_1_0 = -t18*(t145*(t142*(t142*(t142*(90 - t150) - 30) + (-15.0/4.0)) + (-15.0/16.0)) + t145*(t142*(t142*(t142*(t150 - 410) + 702) + (-1953.0/4.0)) + (2287.0/16.0))) - t40
        G_1_1 = -t18*(t147*(t142*(t142*(t142*((765.0/2.0) - t151) + (-1641.0/2.0)) + (12825.0/16.0)) + (-25509.0/64.0)) + t147*(t142*(t142*(t142*(t151 + (15.0/2.0)) + (-15.0/2.0)) + (-45.0/16.0)) + (-75.0/64.0)))
        G_1_2 = -t18*(t149*(t142*(t142*(t142*(-t152 + (-55.0/4.0)) + (-15.0/4.0)) + (-75.0/32.0)) + (-175.0/128.0)) + t149*(t142*(t142*(t142*(t152 + (-305.0/4.0)) + (783.0/4.0)) + (-7821.0/32.0)) + (21615.0/128.0)))
        G_1_3 = -t18*(t154*(t142*(t142*(t142*(-t153 + (-105.0/32.0)) + (-75.0/32.0)) + (-525.0/256.0)) + (-1575.0/1024.0)) + t154*(t142*(t142*(t142*(t153 + (-355.0/32.0)) + (1059.0/32.0)) + (-12831.0/256.0)) + (45015.0/1024.0)))
        G_2_0 = -t18*(t147*(t142*(t142*(t142*(t142*(t142*(3976 - t155) - 8844) + 9043) + (-9677.0/2.0)) + (18987.0/16.0)) + (-2341.0/32.0)) + t147*(t142*(t142*(t142*(t142*(t142*(t155 - 1512) + 1260) - 175) + (-35.0/2.0)) + (-63.0/16.0)) + (-35.0/32.0)))
        G_2_1 = -t18*(t149*(t142*(t142*(t142*(t142*(t142*(910 - t156) - 315) + (-175.0/4.0)) + (-105.0/8.0)) + (-315.0/64.0)) + (-245.0/128.0)) + t149*(t142*(t142*(t142*(t142*(t142*(t156 - 5950) + 15915) + (-84105.0/4.0)) + (127497.0/8.0)) + (-430125.0/64.0)) + (171045.0/128.0))) - t63
        G_2_2 = -t18*(t154*(t142*(t142*(t142*(t142*(t142*(3465 - t157) + (-21615.0/2.0)) + (139595.0/8.0)) + (-272481.0/16.0)) + (1292499.0/128.0)) + (-868505.0/256.0)) + t154*(t142*(t142*(t142*(t142*(t142*(t157 + 35) + (-105.0/2.0)) + (-175.0/8.0)) + (-175.0/16.0)) + (-735.0/128.0)) + (-735.0/256.0)))
        G_2_3 = -t18*(t159*(t142*(t142*(t142*(t142*(t142*(-t158 + (-525.0/8.0)) + (-315.0/16.0)) + (-875.0/64.0)) + (-1225.0/128.0)) + (-6615.0/1024.0)) + (-8085.0/2048.0)) + t159*(t142*(t142*(t142*(t142*(t142*(t158 + (-3955.0/8.0)) + (28155.0/16.0)) + (-214485.0/64.0)) + (510537.0/128.0)) + (-3101481.0/1024.0)) + (2898005.0/2048.0)))
        G_3_0 = -t18*(t149*(t142*(t142*(t142*(t142*(t142*(t142*(t142*(15264 - t160) - 20160) + 8820) - 945) + (-315.0/4.0)) + (-63.0/4.0)) + (-135.0/32.0)) + (-315.0/256.0)) + t149*(t142*(t142*(t142*(t142*(t142*(t142*(t142*(t160 - 31392) + 85696) - 115860) + 90225) + (-157485.0/4.0)) + (33279.0/4.0)) + (-15201.0/32.0)) + (-5445.0/256.0)))
        G_3_1 = -t18*(t154*(t142*(t142*(t142*(t142*(t142*(t142*(t142*(64008 - t161) - 204176) + 338625) + (-1366335.0/4.0)) + (3384525.0/16.0)) + (-1220829.0/16.0)) + (1740789.0/128.0)) + (-662925.0/1024.0)) + t154*(t142*(t142*(t142*(t142*(t142*(t142*(t142*(t161 - 17640) + 15120) - 2205) + (-945.0/4.0)) + (-945.0/16.0)) + (-315.0/16.0)) + (-945.0/128.0)) + (-2835.0/1024.0)))
        G_3_2 = -t18*(t159*(t142*(t142*(t142*(t142*(t142*(t142*(t142*(7140 - t162) - 2520) + (-735.0/2.0)) + (-945.0/8.0)) + (-1575.0/32.0)) + (-735.0/32.0)) + (-2835.0/256.0)) + (-10395.0/2048.0)) + t159*(t142*(t142*(t142*(t142*(t142*(t142*(t142*(t162 - 60900) + 222040) + (-871185.0/2.0)) + (4306705.0/8.0)) + (-13781625.0/32.0)) + (7023215.0/32.0)) + (-17048125.0/256.0)) + (20547035.0/2048.0))) - t92
        G_3_3 = -t18*(t164*(t142*(t142*(t142*(t142*(t142*(t142*(t142*((51345.0/2.0) - t163) - 105245) + (3810345.0/16.0)) + (-22263195.0/64.0)) + (87131525.0/256.0)) + (-57182865.0/256.0)) + (195073725.0/2048.0)) + (-396175745.0/16384.0)) + t164*(t142*(t142*(t142*(t142*(t142*(t142*(t142*(t163 + (315.0/2.0)) - 315) + (-2205.0/16.0)) + (-4725.0/64.0)) + (-11025.0/256.0)) + (-6615.0/256.0)) + (-31185.0/2048.0)) + (-135135.0/16384.0)))
        gA_0 = t109*(math.pi*chi*t142*t166 - t142*t165*((3.0/8.0) - (9.0/8.0)*alpha)) + 2
        gA_1 = t109*(t167*t169 - t169*(t142*(t142*(((15.0/8.0))*alpha + (15.0/8.0)) + (-15.0/2.0)) + (15.0/4.0)))
        gA_2 = t109*(math.pi*chi*t171*t172 - t165*t171*(t142*(t168*((175.0/8.0) - t170) + (-175.0/8.0)) + (35.0/4.0)))
        gA_3 = t109*(t174*t175 - t174*(t142*(t168*(t142*(((945.0/32.0))*alpha + (-4725.0/32.0)) + (315.0/2.0)) + (-945.0/16.0)) + (315.0/16.0)))
        gB_0 = t142*t166*t176
        gB_1 = t167*t168*t176
        gB_2 = t171*t172*t176
        gB_3 = t173*t175*t176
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
        t2 = math.sqrt(theta)**3
        t3 = math.sqrt(math.pi)
        t4 = ((1.0/2.0))*omega + (1.0/2.0)
        t5 = chi0*t3*t4
        t6 = t5/t2
        t7 = kappa*t6
        t8 = ((1.0/2.0))*kappa
        t9 = 1/t1
        t10 = t6*t9
        t11 = ((1.0/8.0))*kappa
        t12 = (1.0/math.sqrt(t0)**3)
        t13 = t12*t6
        t14 = (1.0/math.sqrt(t0)**5)
        t15 = ((1.0/16.0))*t14
        t16 = (1.0/math.sqrt(t0)**7)
        t17 = ((5.0/128.0))*t16
        t18 = (1.0/math.sqrt(t0)**9)
        t19 = ((7.0/256.0))*t18
        t20 = math.sqrt(2)*chi*t3
        t21 = t20*(alpha - 1)*(alpha + 1)
        t22 = 2*kappa
        t23 = kappa**2
        t24 = t23*theta
        t25 = 4*kappa
        t26 = 3*kappa
        t27 = 6*kappa
        t28 = kappa*theta
        t29 = ((3.0/4.0))*kappa
        t30 = ((3.0/2.0))*kappa
        t31 = t14*t6
        t32 = ((1.0/4.0))*kappa
        t33 = t16*t6
        t34 = ((3.0/64.0))*kappa
        t35 = ((3.0/32.0))*kappa
        t36 = t18*t6
        t37 = ((3.0/128.0))*kappa
        t38 = (1.0/math.sqrt(t0)**11)
        t39 = t38*t6
        t40 = 12*kappa
        t41 = kappa**4
        t42 = t41*theta
        t43 = kappa**3
        t44 = 3*t21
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
        t56 = ((9.0/256.0))*kappa
        t57 = ((9.0/64.0))*kappa
        t58 = ((27.0/128.0))*kappa
        t59 = (1.0/math.sqrt(t0)**13)
        t60 = t59*t6
        t61 = 24*kappa
        t62 = 60*kappa
        t63 = kappa**6
        t64 = t63*theta
        t65 = kappa**5
        t66 = 14*kappa
        t67 = 84*kappa
        t68 = 210*kappa
        t69 = 280*kappa
        t70 = 6*t21
        t71 = ((35.0/2.0))*kappa
        t72 = 105*kappa
        t73 = ((525.0/2.0))*kappa
        t74 = 350*kappa
        t75 = ((35.0/4.0))*kappa
        t76 = ((105.0/2.0))*kappa
        t77 = ((525.0/4.0))*kappa
        t78 = 175*kappa
        t79 = ((35.0/32.0))*kappa
        t80 = ((105.0/16.0))*kappa
        t81 = ((525.0/32.0))*kappa
        t82 = ((175.0/8.0))*kappa
        t83 = ((7.0/64.0))*kappa
        t84 = ((21.0/32.0))*kappa
        t85 = ((105.0/64.0))*kappa
        t86 = ((35.0/16.0))*kappa
        t87 = (1.0/math.sqrt(t0)**15)
        t88 = t6*t87
        t89 = 5*kappa
        t90 = 40*kappa
        t91 = 140*kappa
        t92 = kappa**8
        t93 = t92*theta
        t94 = kappa**7
        t95 = 180*kappa
        t96 = 630*kappa
        t97 = 1260*kappa
        t98 = 1575*kappa
        t99 = ((315.0/8.0))*kappa
        t100 = 315*kappa
        t101 = ((2205.0/2.0))*kappa
        t102 = 2205*kappa
        t103 = ((11025.0/4.0))*kappa
        t104 = 10*t21
        t105 = ((525.0/16.0))*kappa
        t106 = ((3675.0/4.0))*kappa
        t107 = ((3675.0/2.0))*kappa
        t108 = ((18375.0/8.0))*kappa
        t109 = ((1575.0/128.0))*kappa
        t110 = ((1575.0/16.0))*kappa
        t111 = ((11025.0/32.0))*kappa
        t112 = ((11025.0/16.0))*kappa
        t113 = ((55125.0/64.0))*kappa
        t114 = ((315.0/256.0))*kappa
        t115 = ((315.0/32.0))*kappa
        t116 = ((2205.0/64.0))*kappa
        t117 = ((2205.0/32.0))*kappa
        t118 = ((11025.0/128.0))*kappa
        t119 = (1.0/math.sqrt(t0)**17)
        t120 = t119*t6
        t121 = 270*kappa
        t122 = 720*kappa
        t123 = kappa**10
        t124 = kappa**9
        t125 = 33*kappa
        t126 = 330*kappa
        t127 = 1485*kappa
        t128 = 3960*kappa
        t129 = 6930*kappa
        t130 = 8316*kappa
        t131 = ((297.0/4.0))*kappa
        t132 = ((1485.0/2.0))*kappa
        t133 = ((13365.0/4.0))*kappa
        t134 = 8910*kappa
        t135 = ((31185.0/2.0))*kappa
        t136 = 18711*kappa
        t137 = ((693.0/8.0))*kappa
        t138 = ((3465.0/4.0))*kappa
        t139 = ((31185.0/8.0))*kappa
        t140 = 10395*kappa
        t141 = ((72765.0/4.0))*kappa
        t142 = ((43659.0/2.0))*kappa
        t143 = 15*t21
        t144 = ((3465.0/64.0))*kappa
        t145 = ((17325.0/32.0))*kappa
        t146 = ((155925.0/64.0))*kappa
        t147 = ((51975.0/8.0))*kappa
        t148 = ((363825.0/32.0))*kappa
        t149 = ((218295.0/16.0))*kappa
        t150 = (1.0/math.sqrt(t0)**19)
        t151 = ((2079.0/128.0))*kappa
        t152 = ((10395.0/64.0))*kappa
        t153 = ((93555.0/128.0))*kappa
        t154 = ((31185.0/16.0))*kappa
        t155 = ((218295.0/64.0))*kappa
        t156 = ((130977.0/32.0))*kappa
        t157 = 1/theta
        t158 = chi*phi*theta
        t159 = alpha*t158
        t160 = math.pi*chi0*t157*t4**2
        t161 = -t8*theta - t8
        t162 = 4*phi
        t163 = t162/math.pi
        t164 = 2*t157
        t165 = theta**2
        t166 = ((3.0/4.0))*t43
        t167 = kappa*(t29 + (-9.0/4.0)) + (3.0/2.0)
        t168 = t166*theta
        t169 = kappa*t167 + theta*(t168 + t23*(t30 + (-9.0/4.0)))
        t170 = t23*(kappa*(kappa*((75.0/16.0) - t51) + (-15.0/2.0)) + (15.0/4.0))
        t171 = t65*theta
        t172 = ((45.0/16.0))*kappa
        t173 = t172 + (-75.0/16.0)
        t174 = ((15.0/16.0))*t171
        t175 = t170 + theta*(t43*(kappa*((75.0/8.0) - t172) + (-15.0/2.0)) + theta*(-t173*t41 - t174))
        t176 = t43*(kappa*(kappa*(kappa*(t79 + (-245.0/32.0)) + (315.0/16.0)) + (-175.0/8.0)) + (35.0/4.0))
        t177 = t80 + (-735.0/32.0)
        t178 = t94*theta
        t179 = ((35.0/8.0))*kappa
        t180 = ((35.0/32.0))*t178
        t181 = t176 + theta*(t41*(kappa*(kappa*(t179 + (-735.0/32.0)) + (315.0/8.0)) + (-175.0/8.0)) + theta*(t65*(kappa*t177 + (315.0/16.0)) + theta*(t180 + t63*(t179 + (-245.0/32.0)))))
        t182 = t41*(kappa*(kappa*(kappa*(kappa*((2835.0/256.0) - t114) + (-315.0/8.0)) + (2205.0/32.0)) + (-945.0/16.0)) + (315.0/16.0))
        t183 = t109 + (-8505.0/128.0)
        t184 = t124*theta
        t185 = ((1575.0/256.0))*kappa
        t186 = ((315.0/256.0))*t184
        t187 = t182 + theta*(t65*(kappa*(kappa*(kappa*((2835.0/64.0) - t185) + (-945.0/8.0)) + (2205.0/16.0)) + (-945.0/16.0)) + theta*(t63*(kappa*(-kappa*t183 + (-945.0/8.0)) + (2205.0/32.0)) + theta*(t94*(kappa*((2835.0/64.0) - t109) + (-315.0/8.0)) + theta*(-t186 + t92*((2835.0/256.0) - t185)))))
        t188 = t65*(kappa*(kappa*(kappa*(kappa*(kappa*(((693.0/512.0))*kappa + (-7623.0/512.0)) + (17325.0/256.0)) + (-10395.0/64.0)) + (3465.0/16.0)) + (-4851.0/32.0)) + (693.0/16.0))
        t189 = ((10395.0/512.0))*kappa
        t190 = t189 + (-38115.0/256.0)
        t191 = kappa**11*theta
        t192 = ((2079.0/256.0))*kappa
        t193 = t188 + theta*(t63*(kappa*(kappa*(kappa*(kappa*(t192 + (-38115.0/512.0)) + (17325.0/64.0)) + (-31185.0/64.0)) + (3465.0/8.0)) + (-4851.0/32.0)) + theta*(t94*(kappa*(kappa*(kappa*t190 + (51975.0/128.0)) + (-31185.0/64.0)) + (3465.0/16.0)) + theta*(t92*(kappa*(kappa*(((3465.0/128.0))*kappa + (-38115.0/256.0)) + (17325.0/64.0)) + (-10395.0/64.0)) + theta*(t124*(kappa*(t189 + (-38115.0/512.0)) + (17325.0/256.0)) + theta*(t123*(t192 + (-7623.0/512.0)) + ((693.0/512.0))*t191)))))
        t194 = dmu0*t157
        t195 = dchi*phi**2*theta
        t196 = dgamma*phi/gamma
        t197 = t5*math.sqrt(theta)
        t198 = t2*t5
        t199 = t5*math.sqrt(theta)**5
        t200 = t5*math.sqrt(theta)**7
        t201 = t5*math.sqrt(theta)**9
        t202 = t43*theta
        t203 = 6*alpha
        t204 = ((1.0/2.0))*alpha + (1.0/2.0)
        t205 = ((1.0/4.0))*t204
        t206 = ((3.0/2.0))*alpha
        t207 = ((1.0/8.0))*t204
        t208 = ((1.0/4.0))*alpha
        t209 = ((1.0/16.0))*t204
        t210 = ((3.0/32.0))*alpha
        t211 = ((1.0/32.0))*t204
        t212 = ((3.0/64.0))*alpha
        t213 = ((1.0/64.0))*t204
        t214 = 60*alpha
        t215 = 45*alpha
        t216 = ((15.0/2.0))*alpha
        t217 = ((15.0/16.0))*alpha
        t218 = ((9.0/32.0))*alpha
        t219 = ((1.0/128.0))*t204
        t220 = 448*alpha
        t221 = 560*alpha
        t222 = 280*alpha
        t223 = 35*alpha
        t224 = ((7.0/2.0))*alpha
        t225 = ((1.0/256.0))*t204
        t226 = 2880*alpha
        t227 = 5040*alpha
        t228 = 4200*alpha
        t229 = 1575*alpha
        t230 = ((315.0/2.0))*alpha
        t231 = ((1.0/512.0))*t204
        t232 = 16896*alpha
        t233 = 38016*alpha
        t234 = 44352*alpha
        t235 = 27720*alpha
        t236 = 8316*alpha
        t237 = ((1.0/1024.0))*t204
        t238 = math.pi*chi
        t239 = t204*(t206 - 3) + (3.0/2.0)
        t240 = t204*(t204*(15 - (15.0/4.0)*alpha) - 15) + (15.0/4.0)
        t241 = t204**2
        t242 = t238*t241
        t243 = ((35.0/4.0))*alpha
        t244 = t204**3
        t245 = t204*(t204*(t204*(t243 + (-105.0/2.0)) + (315.0/4.0)) + (-175.0/4.0)) + (35.0/4.0)
        t246 = t204**4
        t247 = t238*t246
        t248 = t204*(t204*(t204*(t204*((315.0/2.0) - (315.0/16.0)*alpha) - 315) + (2205.0/8.0)) + (-945.0/8.0)) + (315.0/16.0)
        t249 = t204**5
        t250 = t238*t249
        t251 = t204*(t204*(t204*(t204*(t204*(((693.0/16.0))*alpha + (-3465.0/8.0)) + (17325.0/16.0)) + (-10395.0/8.0)) + (3465.0/4.0)) + (-4851.0/16.0)) + (693.0/16.0)
        t252 = t162*(chi + ((1.0/2.0))*dchi*phi)
        A_0_0 = t1*t7
        A_0_1 = -t10*t8
        A_0_2 = -t11*t13
        A_0_3 = -t15*t7
        A_0_4 = -t17*t7
        A_0_5 = -t19*t7
        A_1_0 = -t10*(kappa*(kappa*(t22 + (-13.0/2.0)) + (11.0/2.0)) + theta*(kappa*(kappa*(t25 + (-17.0/2.0)) + 4) + t24*(t22 - 2))) - t21
        A_1_1 = -t13*(kappa*(kappa*((39.0/4.0) - t26) + (-41.0/4.0)) + theta*(kappa*(kappa*((69.0/4.0) - t27) - 17) + t28*(kappa*((15.0/2.0) - t26) - 6)))
        A_1_2 = -t31*(kappa*(kappa*(t29 + (-39.0/16.0)) + (49.0/16.0)) + theta*(kappa*(kappa*(t30 + (-87.0/16.0)) + 7) + t28*(kappa*(t29 - 3) + (9.0/2.0))))
        A_1_3 = -t33*(kappa*(kappa*(t11 + (-13.0/32.0)) + (19.0/32.0)) + theta*(kappa*(kappa*(t32 + (-35.0/32.0)) + (13.0/8.0)) + t28*(kappa*(t11 + (-11.0/16.0)) + (3.0/2.0))))
        A_1_4 = -t36*(kappa*(kappa*(t34 + (-39.0/256.0)) + (65.0/256.0)) + theta*(kappa*(kappa*(t35 + (-123.0/256.0)) + (25.0/32.0)) + t28*(kappa*(t34 + (-21.0/64.0)) + (15.0/16.0))))
        A_1_5 = -t39*(kappa*(kappa*(t37 + (-39.0/512.0)) + (73.0/512.0)) + theta*(kappa*(kappa*(t34 + (-141.0/512.0)) + (61.0/128.0)) + t28*(kappa*(t37 + (-51.0/256.0)) + (45.0/64.0))))
        A_2_0 = -t13*(kappa*(kappa*(kappa*(kappa*((31.0/2.0) - t26) - 27) + (69.0/4.0)) + (-19.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*((99.0/2.0) - t40) - 66) + (123.0/4.0)) - 3) + theta*(t23*(kappa*(kappa*((111.0/2.0) - 18*kappa) - 51) + (27.0/2.0)) + theta*(t42*(3 - t26) + t43*(kappa*((49.0/2.0) - t40) - 12)))))
        A_2_1 = -t31*(kappa*(kappa*(kappa*(kappa*(t45 + (-155.0/4.0)) + (147.0/2.0)) + (-501.0/8.0)) + (359.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t46 + (-545.0/4.0)) + 231) + (-1437.0/8.0)) + 59) + theta*(kappa*(kappa*(kappa*(kappa*(t47 + (-705.0/4.0)) + (519.0/2.0)) + (-351.0/2.0)) + (99.0/2.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t46 + (-395.0/4.0)) + 120) + (-129.0/2.0)) + 12) + t24*(kappa*(kappa*(t45 - 20) + 18) - 6))))) - t44
        A_2_2 = -t33*(kappa*(kappa*(kappa*(kappa*((465.0/16.0) - t48) + (-477.0/8.0)) + (1971.0/32.0)) + (-2061.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*((1785.0/16.0) - t49) + (-891.0/4.0)) + (7209.0/32.0)) + (-927.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*((2565.0/16.0) - t50) + (-2469.0/8.0)) + (4851.0/16.0)) + (-303.0/2.0)) + theta*(kappa*(kappa*(kappa*(kappa*((1635.0/16.0) - t49) + (-375.0/2.0)) + (351.0/2.0)) - 84) + t28*(kappa*(kappa*(kappa*((195.0/8.0) - t48) - 42) + 36) - 15)))))
        A_2_3 = -t36*(kappa*(kappa*(kappa*(kappa*(t51 + (-155.0/32.0)) + (171.0/16.0)) + (-813.0/64.0)) + (1079.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t52 + (-645.0/32.0)) + (363.0/8.0)) + (-3513.0/64.0)) + (147.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t48 + (-1005.0/32.0)) + (1167.0/16.0)) - 90) + (987.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t52 + (-695.0/32.0)) + (105.0/2.0)) + (-1077.0/16.0)) + 47) + t28*(kappa*(kappa*(kappa*(t51 + (-45.0/8.0)) + (57.0/4.0)) + (-39.0/2.0)) + 15)))))
        A_2_4 = -t39*(kappa*(kappa*(kappa*(kappa*(t53 + (-155.0/256.0)) + (183.0/128.0)) + (-969.0/512.0)) + (1535.0/1024.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t54 + (-695.0/256.0)) + (429.0/64.0)) + (-4767.0/512.0)) + (955.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t55 + (-1155.0/256.0)) + (1551.0/128.0)) + (-4491.0/256.0)) + 15) + theta*(kappa*(kappa*(kappa*(kappa*(t54 + (-845.0/256.0)) + (315.0/32.0)) + (-63.0/4.0)) + (55.0/4.0)) + t28*(kappa*(kappa*(kappa*(t53 + (-115.0/128.0)) + 3) + (-45.0/8.0)) + (25.0/4.0))))))
        A_2_5 = -t60*(kappa*(kappa*(kappa*(kappa*(t56 + (-93.0/512.0)) + (117.0/256.0)) + (-675.0/1024.0)) + (1233.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t57 + (-447.0/512.0)) + (297.0/128.0)) + (-3699.0/1024.0)) + (423.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t58 + (-783.0/512.0)) + (1185.0/256.0)) + (-1935.0/256.0)) + (1965.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(t57 + (-597.0/512.0)) + (33.0/8.0)) + (-2007.0/256.0)) + (255.0/32.0)) + t28*(kappa*(kappa*(kappa*(t56 + (-21.0/64.0)) + (87.0/64.0)) + (-207.0/64.0)) + (75.0/16.0))))))
        A_3_0 = -t31*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t25 + (-57.0/2.0)) + (153.0/2.0)) + (-375.0/4.0)) + (195.0/4.0)) + (-99.0/16.0)) + (-9.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t61 + (-293.0/2.0)) + 330) + (-1325.0/4.0)) + (275.0/2.0)) + (-219.0/16.0)) - 1) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(t62 - 305) + 555) + (-1725.0/4.0)) + (515.0/4.0)) + (-15.0/2.0)) + theta*(t43*(kappa*(kappa*(kappa*(80*kappa - 325) + 450) + (-975.0/4.0)) + 40) + theta*(t41*(kappa*(kappa*(t62 + (-365.0/2.0)) + (345.0/2.0)) - 50) + theta*(t64*(t25 - 4) + t65*(kappa*(t61 + (-97.0/2.0)) + 24)))))))
        A_3_1 = -t33*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((399.0/4.0) - t66) + (-1119.0/4.0)) + (3121.0/8.0)) + (-2229.0/8.0)) + (2901.0/32.0)) + (-241.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2149.0/4.0) - t67) - 1356) + (13701.0/8.0)) + (-4465.0/4.0)) + (10635.0/32.0)) + (-201.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(1190 - t68) + (-5325.0/2.0)) + (23865.0/8.0)) + (-13765.0/8.0)) + (7179.0/16.0)) + (-57.0/2.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2765.0/2.0) - t69) - 2685) + (20695.0/8.0)) - 1255) + 261) - 12) + theta*(t23*(kappa*(kappa*(kappa*(kappa*((3535.0/4.0) - t68) + (-5775.0/4.0)) + (4545.0/4.0)) - 420) + 54) + theta*(t42*(kappa*(kappa*((77.0/2.0) - t66) - 36) + 12) + t43*(kappa*(kappa*(kappa*((1169.0/4.0) - t67) - 381) + 222) - 48)))))))
        A_3_2 = -t36*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t71 + (-1995.0/16.0)) + (5835.0/16.0)) + (-18085.0/32.0)) + (15849.0/32.0)) + (-30537.0/128.0)) + (6949.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t72 + (-11235.0/16.0)) + (7785.0/4.0)) + (-92235.0/32.0)) + (38865.0/16.0)) + (-144765.0/128.0)) + (3987.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t73 + (-13125.0/8.0)) + (34245.0/8.0)) + (-192075.0/32.0)) + (153945.0/32.0)) + (-68409.0/32.0)) + (7197.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t74 + (-16275.0/8.0)) + (19815.0/4.0)) + (-207825.0/32.0)) + (9735.0/2.0)) + (-16179.0/8.0)) + 394) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t73 + (-22575.0/16.0)) + (50715.0/16.0)) + (-30525.0/8.0)) + (5205.0/2.0)) - 972) + 165) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t72 + (-8295.0/16.0)) + (2115.0/2.0)) + (-4545.0/4.0)) + 672) - 207) + 24) + t24*(kappa*(kappa*(kappa*(kappa*(t71 + (-315.0/4.0)) + (285.0/2.0)) - 130) + 60) - 12))))))) - t70
        A_3_3 = -t39*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1995.0/32.0) - t75) + (-6075.0/32.0)) + (20565.0/64.0)) + (-20937.0/64.0)) + (51561.0/256.0)) + (-17941.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((11725.0/32.0) - t76) + (-4395.0/4.0)) + (117565.0/64.0)) + (-59245.0/32.0)) + (289347.0/256.0)) + (-24991.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((7175.0/8.0) - t77) + (-42285.0/16.0)) + (278625.0/64.0)) + (-277225.0/64.0)) + (334821.0/128.0)) + (-28617.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((18725.0/16.0) - t78) + (-27045.0/8.0)) + (349975.0/64.0)) + (-42805.0/8.0)) + (50913.0/16.0)) + (-4293.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((27475.0/32.0) - t77) + (-77595.0/32.0)) + (122675.0/32.0)) + (-14665.0/4.0)) + (17061.0/8.0)) + (-1405.0/2.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((10745.0/32.0) - t76) + (-7395.0/8.0)) + (11355.0/8.0)) - 1313) + (1473.0/2.0)) - 234) + t28*(kappa*(kappa*(kappa*(kappa*(kappa*((875.0/16.0) - t75) + (-585.0/4.0)) + (865.0/4.0)) - 190) + 99) - 28)))))))
        A_3_4 = -t60*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t79 + (-1995.0/256.0)) + (6315.0/256.0)) + (-23045.0/512.0)) + (26409.0/512.0)) + (-77577.0/2048.0)) + (35205.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t80 + (-12215.0/256.0)) + (9795.0/64.0)) + (-144495.0/512.0)) + (83465.0/256.0)) + (-493833.0/2048.0)) + (7035.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t81 + (-15575.0/128.0)) + (50745.0/128.0)) + (-378975.0/512.0)) + (442505.0/512.0)) + (-41241.0/64.0)) + (37935.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t82 + (-21175.0/128.0)) + (35115.0/64.0)) + (-532725.0/512.0)) + (4925.0/4.0)) + (-59469.0/64.0)) + (3445.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t81 + (-32375.0/256.0)) + (109515.0/256.0)) + (-26475.0/32.0)) + (15955.0/16.0)) + (-6117.0/8.0)) + (5775.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t80 + (-13195.0/256.0)) + (1425.0/8.0)) + (-11295.0/32.0)) + 437) + (-5505.0/16.0)) + 165) + t28*(kappa*(kappa*(kappa*(kappa*(kappa*(t79 + (-35.0/4.0)) + (495.0/16.0)) + (-505.0/8.0)) + (325.0/4.0)) + (-135.0/2.0)) + 35)))))))
        A_3_5 = -t88*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t83 + (-399.0/512.0)) + (1311.0/512.0)) + (-5105.0/1024.0)) + (6453.0/1024.0)) + (-21717.0/4096.0)) + (11953.0/4096.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t84 + (-2541.0/512.0)) + (135.0/8.0)) + (-34605.0/1024.0)) + (22305.0/512.0)) + (-153027.0/4096.0)) + (21213.0/1024.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t85 + (-105.0/8.0)) + (11925.0/256.0)) + (-98625.0/1024.0)) + (130725.0/1024.0)) + (-228375.0/2048.0)) + (8115.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t86 + (-4725.0/256.0)) + (8805.0/128.0)) + (-151775.0/1024.0)) + (25995.0/128.0)) + (-11715.0/64.0)) + (1685.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t85 + (-7455.0/512.0)) + (29295.0/512.0)) + (-66525.0/512.0)) + (2985.0/16.0)) + (-1395.0/8.0)) + (3375.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t84 + (-3129.0/512.0)) + (3249.0/128.0)) + (-1965.0/32.0)) + (189.0/2.0)) + (-3015.0/32.0)) + (465.0/8.0)) + t28*(kappa*(kappa*(kappa*(kappa*(kappa*(t83 + (-273.0/256.0)) + (75.0/16.0)) + (-195.0/16.0)) + (165.0/8.0)) + (-375.0/16.0)) + (35.0/2.0))))))))
        A_4_0 = -t33*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((91.0/2.0) - t89) - 166) + (1225.0/4.0)) + (-2345.0/8.0)) + (2065.0/16.0)) + (-119.0/8.0)) + (-43.0/32.0)) + (-35.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((647.0/2.0) - t90) - 1036) + (6615.0/4.0)) + (-2695.0/2.0)) + (7945.0/16.0)) + (-189.0/4.0)) + (-113.0/32.0)) + (-5.0/8.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1981.0/2.0) - t91) - 2730) + 3675) + (-9835.0/4.0)) + (11445.0/16.0)) + (-399.0/8.0)) + (-35.0/16.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*((3395.0/2.0) - t69) - 3920) + (8575.0/2.0)) + (-4445.0/2.0)) + (7315.0/16.0)) + (-35.0/2.0)) + theta*(t41*(kappa*(kappa*(kappa*(kappa*((3535.0/2.0) - t74) - 3290) + (11025.0/4.0)) + (-7945.0/8.0)) + (875.0/8.0)) + theta*(t65*(kappa*(kappa*(kappa*((2261.0/2.0) - t69) - 1596) + (3675.0/4.0)) - 175) + theta*(t63*(kappa*(kappa*((847.0/2.0) - t91) - 406) + (245.0/2.0)) + theta*(t93*(5 - t89) + t94*(kappa*((161.0/2.0) - t90) - 40)))))))))
        A_4_1 = -t36*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t49 + (-819.0/4.0)) + 767) + (-12165.0/8.0)) + (27225.0/16.0)) + (-33585.0/32.0)) + (4971.0/16.0)) + (-1593.0/64.0)) + (-405.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t95 + (-5985.0/4.0)) + 5114) + (-74045.0/8.0)) + (37905.0/4.0)) + (-171655.0/32.0)) + (11675.0/8.0)) + (-6861.0/64.0)) + (-25.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t96 + (-18963.0/4.0)) + 14637) + (-95585.0/4.0)) + (176295.0/8.0)) + (-358455.0/32.0)) + (43487.0/16.0)) + (-1401.0/8.0)) + (-135.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t97 + (-33957.0/4.0)) + 23380) + (-135555.0/4.0)) + (110145.0/4.0)) + (-389285.0/32.0)) + (5001.0/2.0)) + (-2085.0/16.0)) - 5) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t98 + (-37485.0/4.0)) + 22645) + (-228025.0/8.0)) + (315945.0/16.0)) + (-57475.0/8.0)) + (4525.0/4.0)) + (-75.0/2.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*(t97 + (-26019.0/4.0)) + 13482) + (-114065.0/8.0)) + 7980) + (-8625.0/4.0)) + 200) + theta*(t41*(kappa*(kappa*(kappa*(kappa*(t96 + (-11025.0/4.0)) + 4739) - 3990) + (3255.0/2.0)) - 250) + theta*(t64*(kappa*(kappa*(t49 - 63) + 60) - 20) + t65*(kappa*(kappa*(kappa*(t95 + (-2583.0/4.0)) + 872) + (-1055.0/2.0)) + 120)))))))))
        A_4_2 = -t39*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((5733.0/16.0) - t99) + (-5509.0/4.0)) + (93135.0/32.0)) + (-235335.0/64.0)) + (359935.0/128.0)) + (-79377.0/64.0)) + (69171.0/256.0)) + (-16445.0/1024.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((43029.0/16.0) - t100) + (-19481.0/2.0)) + (623805.0/32.0)) + (-375045.0/16.0)) + (2193355.0/128.0)) + (-232023.0/32.0)) + (388533.0/256.0)) + (-5525.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((140679.0/16.0) - t101) + (-119427.0/4.0)) + (112455.0/2.0)) + (-2042565.0/32.0)) + (5654055.0/128.0)) + (-1134441.0/64.0)) + (450129.0/128.0)) + (-375.0/2.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((261513.0/16.0) - t102) - 51716) + (1454565.0/16.0)) + (-1542555.0/16.0)) + (7975785.0/128.0)) + (-372963.0/16.0)) + (17139.0/4.0)) + (-835.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((302085.0/16.0) - t103) + (-220955.0/4.0)) + (2870175.0/32.0)) + (-5606055.0/64.0)) + (3318375.0/64.0)) - 17595) + (23025.0/8.0)) + (-475.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((221823.0/16.0) - t102) + (-74277.0/2.0)) + (1757385.0/32.0)) + (-387135.0/8.0)) + 25455) - 7470) + (1995.0/2.0)) - 30) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((100989.0/16.0) - t101) + (-61117.0/4.0)) + (322665.0/16.0)) - 15540) + (13805.0/2.0)) - 1590) + 135) + theta*(t42*(kappa*(kappa*(kappa*(kappa*((1449.0/8.0) - t99) - 336) + 315) - 150) + 30) + t43*(kappa*(kappa*(kappa*(kappa*(kappa*((26019.0/16.0) - t100) - 3493) + 3990) - 2550) + 865) - 120)))))))))
        A_4_3 = -t104 - t60*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t105 + (-9555.0/32.0)) + (9415.0/8.0)) + (-168525.0/64.0)) + (470025.0/128.0)) + (-841025.0/256.0)) + (237955.0/128.0)) + (-318865.0/512.0)) + (212715.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t73 + (-73605.0/32.0)) + (35105.0/4.0)) + (-1222025.0/64.0)) + (831525.0/32.0)) + (-5825075.0/256.0)) + (808455.0/64.0)) + (-2129705.0/512.0)) + (43665.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t106 + (-247695.0/32.0)) + (228165.0/8.0)) + (-1924475.0/32.0)) + (5091975.0/64.0)) + (-17382075.0/256.0)) + (4712055.0/128.0)) + (-1517815.0/128.0)) + (243645.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t107 + (-475545.0/32.0)) + (105455.0/2.0)) + (-3434655.0/32.0)) + (4395545.0/32.0)) + (-29080425.0/256.0)) + (478105.0/8.0)) + (-2393685.0/128.0)) + (46585.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t108 + (-569625.0/32.0)) + (484925.0/8.0)) + (-7586425.0/64.0)) + (18664345.0/128.0)) + (-3710025.0/32.0)) + (1876265.0/32.0)) + (-564045.0/32.0)) + (42025.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t107 + (-435855.0/32.0)) + (177345.0/4.0)) + (-5298125.0/64.0)) + (776405.0/8.0)) + (-2347425.0/32.0)) + (70285.0/2.0)) + (-79695.0/8.0)) + 1380) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t106 + (-208005.0/32.0)) + (161035.0/8.0)) + (-569625.0/16.0)) + (628915.0/16.0)) + (-222125.0/8.0)) + (24585.0/2.0)) - 3170) + 385) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t73 + (-56595.0/32.0)) + 5180) + (-137375.0/16.0)) + (17545.0/2.0)) + (-22525.0/4.0)) + 2200) - 475) + 40) + t24*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t105 - 210) + (1155.0/2.0)) + (-3535.0/4.0)) + (1625.0/2.0)) - 450) + 140) - 20)))))))))
        A_4_4 = -t88*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((28665.0/256.0) - t109) + (-28945.0/64.0)) + (545475.0/512.0)) + (-1653075.0/1024.0)) + (3345675.0/2048.0)) + (-1132605.0/1024.0)) + (1987815.0/4096.0)) + (-2073425.0/16384.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((226485.0/256.0) - t110) + (-113225.0/32.0)) + (4232725.0/512.0)) + (-3184725.0/256.0)) + (25629275.0/2048.0)) + (-4315735.0/512.0)) + (15080925.0/4096.0)) + (-979275.0/1024.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((782775.0/256.0) - t111) + (-774375.0/64.0)) + (3585575.0/128.0)) + (-21410025.0/512.0)) + (85541775.0/2048.0)) + (-28627525.0/1024.0)) + (24871275.0/2048.0)) + (-401625.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1545705.0/256.0) - t112) + (-188965.0/8.0)) + (13855485.0/256.0)) + (-20490015.0/256.0)) + (162335225.0/2048.0)) + (-13475805.0/256.0)) + (2906115.0/128.0)) + (-23315.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1907325.0/256.0) - t113) + (-1842575.0/64.0)) + (33382475.0/512.0)) + (-97641075.0/1024.0)) + (95680125.0/1024.0)) + (-1965825.0/32.0)) + 26250) + (-427325.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1506015.0/256.0) - t112) + (-717885.0/32.0)) + (25667425.0/512.0)) + (-9259425.0/128.0)) + (2238225.0/32.0)) + (-181515.0/4.0)) + (612465.0/32.0)) + (-38475.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((743085.0/256.0) - t111) + (-698425.0/64.0)) + (6148275.0/256.0)) + (-545475.0/16.0)) + (518275.0/16.0)) + (-165045.0/8.0)) + (136575.0/16.0)) - 2100) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((209475.0/256.0) - t110) + (-48475.0/16.0)) + (104825.0/16.0)) + (-18225.0/2.0)) + (135275.0/16.0)) + (-10475.0/2.0)) + 2100) - 500) + t28*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((12915.0/128.0) - t109) + (-735.0/2.0)) + (3115.0/4.0)) + (-8445.0/8.0)) + (7575.0/8.0)) - 560) + 210) - 45)))))))))
        A_4_5 = -t120*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t114 + (-5733.0/512.0)) + (5929.0/128.0)) + (-117075.0/1024.0)) + (381135.0/2048.0)) + (-853495.0/4096.0)) + (332157.0/2048.0)) + (-707871.0/8192.0)) + (977965.0/32768.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t115 + (-46431.0/512.0)) + (24227.0/64.0)) + (-963795.0/1024.0)) + (789135.0/512.0)) + (-7104985.0/4096.0)) + (1388517.0/1024.0)) + (-5940771.0/8192.0)) + (64295.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t116 + (-164493.0/512.0)) + (173355.0/128.0)) + (-1738275.0/512.0)) + (5733105.0/1024.0)) + (-25964985.0/4096.0)) + (10202697.0/2048.0)) + (-1370055.0/512.0)) + (1906575.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t117 + (-332955.0/512.0)) + (88655.0/32.0)) + (-3589005.0/512.0)) + (5967255.0/512.0)) + (-54446395.0/4096.0)) + (2691525.0/256.0)) + (-11632875.0/2048.0)) + (126985.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t118 + (-421155.0/512.0)) + (453635.0/128.0)) + (-9279375.0/1024.0)) + (31158015.0/2048.0)) + (-17927575.0/1024.0)) + (7148235.0/512.0)) + (-972345.0/128.0)) + (42775.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t117 + (-340893.0/512.0)) + (185787.0/64.0)) + (-7691775.0/1024.0)) + (816585.0/64.0)) + (-7602255.0/512.0)) + (95739.0/8.0)) + (-105231.0/16.0)) + (18645.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t116 + (-172431.0/512.0)) + (190309.0/128.0)) + (-499065.0/128.0)) + (1719585.0/256.0)) + (-253815.0/32.0)) + 6486) + (-57831.0/16.0)) + (20825.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t115 + (-49833.0/512.0)) + (6965.0/16.0)) + (-296625.0/256.0)) + (16245.0/8.0)) - 2445) + 2043) + (-18615.0/16.0)) + 425) + t28*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t114 + (-1575.0/128.0)) + (1785.0/32.0)) + (-2415.0/16.0)) + 270) + (-1335.0/4.0)) + (1155.0/4.0)) + (-345.0/2.0)) + (135.0/2.0))))))))))
        A_5_0 = -t36*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t27 + (-133.0/2.0)) + (615.0/2.0)) + (-3051.0/4.0)) + (2163.0/2.0)) + (-13671.0/16.0)) + (5229.0/16.0)) + (-1095.0/32.0)) + (-189.0/64.0)) + (-159.0/256.0)) + (-43.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t62 + (-1209.0/2.0)) + 2520) + (-22329.0/4.0)) + 6993) + (-77175.0/16.0)) + (6363.0/4.0)) + (-4545.0/32.0)) + (-333.0/32.0)) + (-483.0/256.0)) + (-15.0/32.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t121 - 2448) + 9090) + (-70875.0/4.0)) + (38493.0/2.0)) + (-90405.0/8.0)) + (24759.0/8.0)) + (-7065.0/32.0)) + (-765.0/64.0)) + (-81.0/64.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t122 - 5802) + 18900) + (-127197.0/4.0)) + 29190) + (-112455.0/8.0)) + (12033.0/4.0)) + (-4875.0/32.0)) + (-9.0/2.0)) + theta*(t41*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t97 - 8883) + 24885) + (-140805.0/4.0)) + (52605.0/2.0)) + (-156555.0/16.0)) + (23373.0/16.0)) + (-315.0/8.0)) + theta*(t65*(kappa*(kappa*(kappa*(kappa*(kappa*(1512*kappa - 9135) + 21420) + (-98091.0/4.0)) + 14049) + (-57771.0/16.0)) + (567.0/2.0)) + theta*(t63*(kappa*(kappa*(kappa*(kappa*(t97 - 6342) + 11970) + (-41769.0/4.0)) + (8211.0/2.0)) + (-2205.0/4.0)) + theta*(t94*(kappa*(kappa*(kappa*(t122 - 2898) + 4140) + (-9855.0/4.0)) + 504) + theta*(t92*(kappa*(kappa*(t121 + (-1629.0/2.0)) + (1575.0/2.0)) - 243) + theta*(t123*theta*(t27 - 6) + t124*(kappa*(t62 + (-241.0/2.0)) + 60)))))))))))
        A_5_1 = -t39*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1463.0/4.0) - t125) + (-6885.0/4.0)) + (35745.0/8.0)) + (-27777.0/4.0)) + (209181.0/32.0)) + (-113799.0/32.0)) + (61605.0/64.0)) + (-9345.0/128.0)) + (-2379.0/512.0)) + (-367.0/512.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((13541.0/4.0) - t126) - 14715) + (281877.0/8.0)) + (-100983.0/2.0)) + (1403115.0/32.0)) - 22029) + (352605.0/64.0)) + (-24681.0/64.0)) + (-11577.0/512.0)) + (-415.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((28017.0/2.0) - t127) - 55845) + (978831.0/8.0)) + (-640431.0/4.0)) + (1013565.0/8.0)) + (-925281.0/16.0)) + (836865.0/64.0)) + (-104961.0/128.0)) + (-10791.0/256.0)) + (-315.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(34089 - t128) - 123570) + (1962081.0/8.0)) - 289443) + (3284715.0/16.0)) + (-665637.0/8.0)) + (1053015.0/64.0)) + (-7041.0/8.0)) + (-597.0/16.0)) + (-15.0/4.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((107877.0/2.0) - t129) + (-351855.0/2.0)) + (2498517.0/8.0)) + (-1307775.0/4.0)) + (6499605.0/32.0)) + (-2260167.0/32.0)) + (369915.0/32.0)) + (-1911.0/4.0)) + (-105.0/8.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((115731.0/2.0) - t130) - 167580) + (2093175.0/8.0)) + (-474831.0/2.0)) + (3994431.0/32.0)) + (-281673.0/8.0)) + (34335.0/8.0)) - 105) + theta*(t41*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(42504 - t129) - 107415) + (1152837.0/8.0)) + (-438081.0/4.0)) + (737205.0/16.0)) + (-37905.0/4.0)) + (2625.0/4.0)) + theta*(t65*(kappa*(kappa*(kappa*(kappa*(kappa*(21021 - t128) - 45270) + (403371.0/8.0)) - 30354) + (18375.0/2.0)) - 1050) + theta*(t63*(kappa*(kappa*(kappa*(kappa*((26631.0/4.0) - t127) + (-47205.0/4.0)) + (41283.0/4.0)) - 4428) + 735) + theta*(t93*(kappa*(kappa*((187.0/2.0) - t125) - 90) + 30) + t94*(kappa*(kappa*(kappa*((4829.0/4.0) - t126) - 1665) + 1029) - 240)))))))))))
        A_5_2 = -t60*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t131 + (-13167.0/16.0)) + (63045.0/16.0)) + (-341361.0/32.0)) + (286809.0/16.0)) + (-2466549.0/128.0)) + (1677591.0/128.0)) + (-1360485.0/256.0)) + (561321.0/512.0)) + (-131517.0/2048.0)) + (-6417.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t132 + (-124047.0/16.0)) + (70065.0/2.0)) + (-2870991.0/32.0)) + (1144203.0/8.0)) + (-18727425.0/128.0)) + (3039039.0/32.0)) + (-9432135.0/256.0)) + (1864233.0/256.0)) + (-835893.0/2048.0)) + (-1215.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t133 + (-130977.0/4.0)) + (556245.0/4.0)) + (-10729989.0/32.0)) + (8067879.0/16.0)) + (-31197885.0/64.0)) + (19167417.0/64.0)) + (-28179615.0/256.0)) + (10548489.0/512.0)) + (-278739.0/256.0)) + (-11985.0/256.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t134 + (-326403.0/4.0)) + (648315.0/2.0)) + (-23416371.0/32.0)) + (4123269.0/4.0)) + (-59748105.0/64.0)) + (17183439.0/32.0)) + (-47217285.0/256.0)) + (257019.0/8.0)) + (-100269.0/64.0)) + (-495.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t135 + (-1062369.0/8.0)) + (3925215.0/8.0)) + (-32952339.0/32.0)) + (21550599.0/16.0)) + (-144619545.0/128.0)) + (76728519.0/128.0)) + (-3018015.0/16.0)) + (476007.0/16.0)) + (-10287.0/8.0)) + (-675.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t136 + (-1178793.0/8.0)) + (1005795.0/2.0)) + (-31127733.0/32.0)) + (9343467.0/8.0)) + (-114379629.0/128.0)) + (856233.0/2.0)) + (-3829665.0/32.0)) + 16296) + (-9225.0/16.0)) - 15) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t135 + (-451143.0/4.0)) + (1410255.0/4.0)) + (-19886391.0/32.0)) + (10791081.0/16.0)) + (-7368585.0/16.0)) + (3086685.0/16.0)) + (-363825.0/8.0)) + (19425.0/4.0)) + (-225.0/2.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t134 + (-234927.0/4.0)) + (332685.0/2.0)) + (-8421489.0/32.0)) + 252594) + (-1191705.0/8.0)) + 51705) + (-37125.0/4.0)) + 600) + theta*(t41*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t133 + (-318087.0/16.0)) + (804645.0/16.0)) - 69903) + 57411) - 27690) + (14355.0/2.0)) - 750) + theta*(t64*(kappa*(kappa*(kappa*(kappa*(t131 + (-693.0/2.0)) + (1305.0/2.0)) - 621) + 300) - 60) + t65*(kappa*(kappa*(kappa*(kappa*(kappa*(t132 + (-63063.0/16.0)) + 8730) + (-41283.0/4.0)) + 6864) + (-4875.0/2.0)) + 360)))))))))))
        A_5_3 = -t88*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((30723.0/32.0) - t137) + (-149625.0/32.0)) + (842373.0/64.0)) + (-757365.0/32.0)) + (7245441.0/256.0)) + (-5797059.0/256.0)) + (6053945.0/512.0)) + (-3849813.0/1024.0)) + (2520345.0/4096.0)) + (-116587.0/4096.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((294525.0/32.0) - t138) + (-344925.0/8.0)) + (7496685.0/64.0)) + (-3262875.0/16.0)) + (60617235.0/256.0)) + (-5901375.0/32.0)) + (48095925.0/512.0)) + (-14942925.0/512.0)) + (19129935.0/4096.0)) + (-215685.0/1024.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((634095.0/16.0) - t139) + (-1425375.0/8.0)) + (29815695.0/64.0)) + (-25044075.0/32.0)) + (14062545.0/16.0)) + (-84919185.0/128.0)) + (167978025.0/512.0)) + (-101460405.0/1024.0)) + (31566555.0/2048.0)) + (-86025.0/128.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((807345.0/8.0) - t140) + (-1737225.0/4.0)) + (69719265.0/64.0)) + (-14070315.0/8.0)) + (243356715.0/128.0)) + (-88522245.0/64.0)) + (337848375.0/512.0)) + (-12308415.0/64.0)) + (922755.0/32.0)) - 1205) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2692305.0/16.0) - t141) + (-11058075.0/16.0)) + (106018605.0/64.0)) + (-81849915.0/32.0)) + (677245905.0/256.0)) + (-471434355.0/256.0)) + (215095125.0/256.0)) + (-467775.0/2.0)) + (1067835.0/32.0)) + (-41925.0/32.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((3070683.0/16.0) - t142) - 749700) + (109381671.0/64.0)) + (-40136355.0/16.0)) + (630608391.0/256.0)) + (-103987611.0/64.0)) + (11205495.0/16.0)) + (-733173.0/4.0)) + (779535.0/32.0)) + (-7005.0/8.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((606375.0/4.0) - t141) + (-4487175.0/8.0)) + (77388885.0/64.0)) + (-53571525.0/32.0)) + (197751015.0/128.0)) + (-7620795.0/8.0)) + (761775.0/2.0)) + (-730905.0/8.0)) + (174135.0/16.0)) + (-665.0/2.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((654885.0/8.0) - t140) + (-1141875.0/4.0)) + (36978795.0/64.0)) + (-2987775.0/4.0)) + (2554965.0/4.0)) - 360945) + (1040475.0/8.0)) - 27315) + 2685) - 60) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((925155.0/32.0) - t139) + (-3022425.0/32.0)) + (5689845.0/32.0)) - 211680) + (657405.0/4.0)) + (-330075.0/4.0)) + (101925.0/4.0)) - 4260) + 270) + theta*(t42*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((9009.0/16.0) - t137) - 1575) + 2457) - 2310) + (2625.0/2.0)) - 420) + 60) + t43*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((192885.0/32.0) - t138) + (-146475.0/8.0)) + (63315.0/2.0)) - 34020) + (92925.0/4.0)) - 9825) + 2350) - 240)))))))))))
        A_5_4 = -t120*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t144 + (-153615.0/256.0)) + (760725.0/256.0)) + (-4441185.0/512.0)) + (4238745.0/256.0)) + (-44316405.0/2048.0)) + (40265895.0/2048.0)) + (-50454325.0/4096.0)) + (42092745.0/8192.0)) + (-43212765.0/32768.0)) + (5688095.0/32768.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t145 + (-1498035.0/256.0)) + 28350) + (-41562675.0/512.0)) + (19499235.0/128.0)) + (-401596125.0/2048.0)) + (89990445.0/512.0)) + (-445537675.0/4096.0)) + (183782265.0/4096.0)) + (-373470465.0/32768.0)) + (6083125.0/4096.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t146 + (-821205.0/32.0)) + (7775775.0/64.0)) + (-174463065.0/512.0)) + (160651575.0/256.0)) + (-813132075.0/1024.0)) + (717492285.0/1024.0)) + (-1750662675.0/4096.0)) + (1425053385.0/8192.0)) + (-357456825.0/8192.0)) + (11501025.0/2048.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t147 + (-4265415.0/64.0)) + (9854775.0/32.0)) + (-432400815.0/512.0)) + (97486305.0/64.0)) + (-1935590685.0/1024.0)) + (838488315.0/512.0)) + (-4021871625.0/4096.0)) + (100648095.0/256.0)) + (-49708215.0/512.0)) + (196715.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t148 + (-14528745.0/128.0)) + (65433375.0/128.0)) + (-700455735.0/512.0)) + (617110935.0/256.0)) + (-5990602065.0/2048.0)) + (5079246375.0/2048.0)) + (-1491165375.0/1024.0)) + (73127565.0/128.0)) + (-4424895.0/32.0)) + (274355.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t149 + (-16954245.0/128.0)) + (18577125.0/32.0)) + (-774530505.0/512.0)) + (332330355.0/128.0)) + (-6286242585.0/2048.0)) + (649182555.0/256.0)) + (-371418075.0/256.0)) + (2218125.0/4.0)) + (-261405.0/2.0)) + 15735) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t148 + (-6864165.0/64.0)) + (29227275.0/64.0)) + (-591678675.0/512.0)) + (492782745.0/256.0)) + (-1129926525.0/512.0)) + (226088835.0/128.0)) + (-15644475.0/16.0)) + 360990) + (-1312125.0/16.0)) + (151375.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t147 + (-3808035.0/64.0)) + (7860825.0/32.0)) + (-308104965.0/512.0)) + (15495375.0/16.0)) + (-68493075.0/64.0)) + (1646385.0/2.0)) - 436350) + 153525) + (-264225.0/8.0)) + 3550) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t146 + (-5540535.0/256.0)) + (22130325.0/256.0)) + (-26141535.0/128.0)) + (2525985.0/8.0)) + (-1334235.0/4.0)) + (487485.0/2.0)) - 121725) + (79755.0/2.0)) + (-15705.0/2.0)) + (1485.0/2.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t145 + (-1193115.0/256.0)) + (574875.0/32.0)) + (-1303785.0/32.0)) + 60060) - 59955) + 40890) + (-74875.0/4.0)) + 5460) + (-1815.0/2.0)) + 60) + t24*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t144 + (-28875.0/64.0)) + (26775.0/16.0)) + (-7245.0/2.0)) + 5040) + (-9345.0/2.0)) + (5775.0/2.0)) - 1150) + 270) - 30))))))))))) - t143
        A_5_5 = -t150*t6*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((92169.0/512.0) - t151) + (-463995.0/512.0)) + (2802303.0/1024.0)) + (-2821119.0/512.0)) + (31826403.0/4096.0)) + (-32094297.0/4096.0)) + (46331835.0/8192.0)) + (-47001663.0/16384.0)) + (64093707.0/65536.0)) + (-13365297.0/65536.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((914067.0/512.0) - t152) + (-1142505.0/128.0)) + (27439587.0/1024.0)) + (-13742169.0/256.0)) + (308692125.0/4096.0)) + (-19379511.0/256.0)) + (446063835.0/8192.0)) + (-225550071.0/8192.0)) + (613431009.0/65536.0)) + (-31899645.0/16384.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2039499.0/256.0) - t153) + (-5061735.0/128.0)) + (120802185.0/1024.0)) + (-120323889.0/512.0)) + (336171045.0/1024.0)) + (-672314967.0/2048.0)) + (1926503895.0/8192.0)) + (-1941064575.0/16384.0)) + (1315429371.0/32768.0)) + (-68189775.0/8192.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2696463.0/128.0) - t154) + (-6641775.0/64.0)) + (314862471.0/1024.0)) + (-77918085.0/128.0)) + (1731684045.0/2048.0)) + (-861301539.0/1024.0)) + (4912428225.0/8192.0)) + (-307980651.0/1024.0)) + (207869895.0/2048.0)) + (-10736295.0/512.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((9357579.0/256.0) - t155) + (-45733905.0/256.0)) + (538017795.0/1024.0)) + (-528883425.0/512.0)) + (5838914235.0/4096.0)) + (-5772852729.0/4096.0)) + (4092063465.0/4096.0)) + (-255163755.0/512.0)) + (171360855.0/1024.0)) + (-2201955.0/64.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((11133045.0/256.0) - t156) + (-6745095.0/32.0)) + (629709633.0/1024.0)) + (-307107297.0/256.0)) + (6730081449.0/4096.0)) + (-1651417803.0/1024.0)) + (1162409115.0/1024.0)) + (-71994657.0/128.0)) + (12009861.0/64.0)) + (-613641.0/16.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((1149687.0/32.0) - t155) + (-22096305.0/128.0)) + (511219107.0/1024.0)) + (-494272863.0/512.0)) + (2684173695.0/2048.0)) + (-652866669.0/512.0)) + (455532945.0/512.0)) + (-6992391.0/16.0)) + (4626351.0/32.0)) - 29295) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2604987.0/128.0) - t154) + (-6201405.0/64.0)) + (284222925.0/1024.0)) + (-34008723.0/64.0)) + (182770035.0/256.0)) + (-43974837.0/64.0)) + (7584945.0/16.0)) + (-460335.0/2.0)) + 75249) - 15075) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((3873177.0/512.0) - t153) + (-18265275.0/512.0)) + (51777873.0/512.0)) + (-6125175.0/32.0)) + (32508735.0/128.0)) + (-1928781.0/8.0)) + (1310925.0/8.0)) - 78273) + (100575.0/4.0)) + (-19755.0/4.0)) + theta*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((853083.0/512.0) - t152) + (-995715.0/128.0)) + (2790585.0/128.0)) + (-325815.0/8.0)) + (425775.0/8.0)) + (-99261.0/2.0)) + 33030) - 15390) + (19215.0/4.0)) - 915) + t28*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((42273.0/256.0) - t151) + (-48825.0/64.0)) + (135135.0/64.0)) - 3885) + (19929.0/4.0)) - 4536) + 2925) - 1305) + (765.0/2.0)) - 66)))))))))))
        sB_0 = -t157
        sB_1 = 0.0
        sB_2 = 0.0
        sB_3 = 0.0
        sB_4 = 0.0
        sB_5 = 0.0
        sA_0 = t157*(t158 + t159 + theta - 1) + t163*(t160*t161 + t160*t8)
        sA_1 = t163*(t160*t169 - t160*(kappa*t167 - t165*t166)) + t164
        sA_2 = t163*(t160*t175 - t160*(t165*(((15.0/8.0))*t171 + t173*t41) + t170))
        sA_3 = t163*(t160*t181 - t160*(t165*(t65*(-kappa*t177 + (-315.0/16.0)) + theta*(-(105.0/32.0)*t178 + t63*((245.0/16.0) - t75))) + t176))
        sA_4 = t163*(t160*t187 - t160*(t165*(t63*(kappa*(kappa*t183 + (945.0/8.0)) + (-2205.0/32.0)) + theta*(t94*(kappa*(((1575.0/64.0))*kappa + (-2835.0/32.0)) + (315.0/4.0)) + theta*(((315.0/64.0))*t184 + t92*(((4725.0/256.0))*kappa + (-8505.0/256.0))))) + t182))
        sA_5 = t163*(t160*t193 - t160*(t165*(t94*(kappa*(kappa*(-kappa*t190 + (-51975.0/128.0)) + (31185.0/64.0)) + (-3465.0/16.0)) + theta*(t92*(kappa*(kappa*((38115.0/128.0) - t144) + (-17325.0/32.0)) + (10395.0/32.0)) + theta*(t124*(kappa*((114345.0/512.0) - (31185.0/512.0)*kappa) + (-51975.0/256.0)) + theta*(t123*((7623.0/128.0) - (2079.0/64.0)*kappa) - (3465.0/512.0)*t191)))) + t188))
        sC_0 = t157*(alpha*t195 + 2*t158 + 2*t159 + t195 - t196 + theta) + t161*t194
        sC_1 = t164*t196 + t169*t194
        sC_2 = t175*t194
        sC_3 = t181*t194
        sC_4 = t187*t194
        sC_5 = t193*t194
        K_0_0 = t197*t8*t9
        K_0_1 = t11*t12*t198
        K_0_2 = kappa*t15*t199
        K_0_3 = kappa*t17*t200
        K_0_4 = kappa*t19*t201
        K_1_0 = -t12*t197*(kappa*(kappa*(t26 + (-9.0/4.0)) + (-3.0/4.0)) + theta*(3*t202 + t23*(t27 + (-9.0/4.0))))
        K_1_1 = -t14*t198*(kappa*(kappa*(-t29 + (-9.0/16.0)) + (-9.0/16.0)) + theta*(-t168 + t23*(-t30 + (-9.0/16.0))))
        K_1_2 = -t16*t199*(kappa*(kappa*(-t11 + (-9.0/32.0)) + (-15.0/32.0)) + theta*(-(1.0/8.0)*t202 + t23*(-t32 + (-9.0/32.0))))
        K_1_3 = -t18*t200*(kappa*(kappa*(-t34 + (-45.0/256.0)) + (-105.0/256.0)) + theta*(-(3.0/64.0)*t202 + t23*(-t35 + (-45.0/256.0))))
        K_1_4 = -t201*t38*(kappa*(kappa*(-t37 + (-63.0/512.0)) + (-189.0/512.0)) + theta*(-(3.0/128.0)*t202 + t23*(-t34 + (-63.0/512.0))))
        K_2_0 = -t14*t197*(kappa*(kappa*(kappa*(kappa*((75.0/4.0) - t45) + (-15.0/2.0)) + (-15.0/8.0)) + (-15.0/16.0)) + theta*(t23*(kappa*(kappa*((225.0/4.0) - t46) - 15) + (-15.0/8.0)) + theta*(t43*(kappa*((225.0/4.0) - t47) + (-15.0/2.0)) + theta*(-(15.0/2.0)*t171 + t41*((75.0/4.0) - t46)))))
        K_2_1 = -t16*t198*(kappa*(kappa*(kappa*(kappa*(t48 + (-75.0/16.0)) + (-15.0/8.0)) + (-45.0/32.0)) + (-75.0/64.0)) + theta*(t23*(kappa*(kappa*(t49 + (-225.0/16.0)) + (-15.0/4.0)) + (-45.0/32.0)) + theta*(t43*(kappa*(t50 + (-225.0/16.0)) + (-15.0/8.0)) + theta*(((45.0/8.0))*t171 + t41*(t49 + (-75.0/16.0))))))
        K_2_2 = -t18*t199*(kappa*(kappa*(kappa*(kappa*(-t51 + (-25.0/32.0)) + (-15.0/16.0)) + (-75.0/64.0)) + (-175.0/128.0)) + theta*(t23*(kappa*(kappa*(-t52 + (-75.0/32.0)) + (-15.0/8.0)) + (-75.0/64.0)) + theta*(t43*(kappa*(-t48 + (-75.0/32.0)) + (-15.0/16.0)) + theta*(-t174 + t41*(-t52 + (-25.0/32.0))))))
        K_2_3 = -t200*t38*(kappa*(kappa*(kappa*(kappa*(-t53 + (-75.0/256.0)) + (-75.0/128.0)) + (-525.0/512.0)) + (-1575.0/1024.0)) + theta*(t23*(kappa*(kappa*(-t54 + (-225.0/256.0)) + (-75.0/64.0)) + (-525.0/512.0)) + theta*(t43*(kappa*(-t55 + (-225.0/256.0)) + (-75.0/128.0)) + theta*(-(15.0/128.0)*t171 + t41*(-t54 + (-75.0/256.0))))))
        K_2_4 = -t201*t59*(kappa*(kappa*(kappa*(kappa*(-t56 + (-75.0/512.0)) + (-105.0/256.0)) + (-945.0/1024.0)) + (-3465.0/2048.0)) + theta*(t23*(kappa*(kappa*(-t57 + (-225.0/512.0)) + (-105.0/128.0)) + (-945.0/1024.0)) + theta*(t43*(kappa*(-t58 + (-225.0/512.0)) + (-105.0/256.0)) + theta*(-(9.0/256.0)*t171 + t41*(-t57 + (-75.0/512.0))))))
        K_3_0 = -t16*t197*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t66 + (-245.0/4.0)) + (315.0/4.0)) + (-175.0/8.0)) + (-35.0/8.0)) + (-63.0/32.0)) + (-35.0/32.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(t67 + (-1225.0/4.0)) + 315) + (-525.0/8.0)) + (-35.0/4.0)) + (-63.0/32.0)) + theta*(t43*(kappa*(kappa*(kappa*(t68 + (-1225.0/2.0)) + (945.0/2.0)) + (-525.0/8.0)) + (-35.0/8.0)) + theta*(t41*(kappa*(kappa*(t69 + (-1225.0/2.0)) + 315) + (-175.0/8.0)) + theta*(t65*(kappa*(t68 + (-1225.0/4.0)) + (315.0/4.0)) + theta*(14*t178 + t63*(t67 + (-245.0/4.0))))))))
        K_3_1 = -t18*t198*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((735.0/16.0) - t71) + (-315.0/16.0)) + (-175.0/32.0)) + (-105.0/32.0)) + (-315.0/128.0)) + (-245.0/128.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*((3675.0/16.0) - t72) + (-315.0/4.0)) + (-525.0/32.0)) + (-105.0/16.0)) + (-315.0/128.0)) + theta*(t43*(kappa*(kappa*(kappa*((3675.0/8.0) - t73) + (-945.0/8.0)) + (-525.0/32.0)) + (-105.0/32.0)) + theta*(t41*(kappa*(kappa*((3675.0/8.0) - t74) + (-315.0/4.0)) + (-175.0/32.0)) + theta*(t65*(kappa*((3675.0/16.0) - t73) + (-315.0/16.0)) + theta*(-(35.0/2.0)*t178 + t63*((735.0/16.0) - t72)))))))
        K_3_2 = -t199*t38*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t75 + (-245.0/32.0)) + (-105.0/32.0)) + (-175.0/64.0)) + (-175.0/64.0)) + (-735.0/256.0)) + (-735.0/256.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(t76 + (-1225.0/32.0)) + (-105.0/8.0)) + (-525.0/64.0)) + (-175.0/32.0)) + (-735.0/256.0)) + theta*(t43*(kappa*(kappa*(kappa*(t77 + (-1225.0/16.0)) + (-315.0/16.0)) + (-525.0/64.0)) + (-175.0/64.0)) + theta*(t41*(kappa*(kappa*(t78 + (-1225.0/16.0)) + (-105.0/8.0)) + (-175.0/64.0)) + theta*(t65*(kappa*(t77 + (-1225.0/32.0)) + (-105.0/32.0)) + theta*(((35.0/4.0))*t178 + t63*(t76 + (-245.0/32.0))))))))
        K_3_3 = -t200*t59*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(-t79 + (-245.0/256.0)) + (-315.0/256.0)) + (-875.0/512.0)) + (-1225.0/512.0)) + (-6615.0/2048.0)) + (-8085.0/2048.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(-t80 + (-1225.0/256.0)) + (-315.0/64.0)) + (-2625.0/512.0)) + (-1225.0/256.0)) + (-6615.0/2048.0)) + theta*(t43*(kappa*(kappa*(kappa*(-t81 + (-1225.0/128.0)) + (-945.0/128.0)) + (-2625.0/512.0)) + (-1225.0/512.0)) + theta*(t41*(kappa*(kappa*(-t82 + (-1225.0/128.0)) + (-315.0/64.0)) + (-875.0/512.0)) + theta*(t65*(kappa*(-t81 + (-1225.0/256.0)) + (-315.0/256.0)) + theta*(-t180 + t63*(-t80 + (-245.0/256.0))))))))
        K_3_4 = -t201*t87*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(-t83 + (-147.0/512.0)) + (-315.0/512.0)) + (-1225.0/1024.0)) + (-2205.0/1024.0)) + (-14553.0/4096.0)) + (-21021.0/4096.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(-t84 + (-735.0/512.0)) + (-315.0/128.0)) + (-3675.0/1024.0)) + (-2205.0/512.0)) + (-14553.0/4096.0)) + theta*(t43*(kappa*(kappa*(kappa*(-t85 + (-735.0/256.0)) + (-945.0/256.0)) + (-3675.0/1024.0)) + (-2205.0/1024.0)) + theta*(t41*(kappa*(kappa*(-t86 + (-735.0/256.0)) + (-315.0/128.0)) + (-1225.0/1024.0)) + theta*(t65*(kappa*(-t85 + (-735.0/512.0)) + (-315.0/512.0)) + theta*(-(7.0/64.0)*t178 + t63*(-t84 + (-147.0/512.0))))))))
        K_4_0 = -t18*t197*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((567.0/4.0) - t49) - 315) + (2205.0/8.0)) + (-945.0/16.0)) + (-315.0/32.0)) + (-63.0/16.0)) + (-135.0/64.0)) + (-315.0/256.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((3969.0/4.0) - t95) - 1890) + (11025.0/8.0)) + (-945.0/4.0)) + (-945.0/32.0)) + (-63.0/8.0)) + (-135.0/64.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*((11907.0/4.0) - t96) - 4725) + (11025.0/4.0)) + (-2835.0/8.0)) + (-945.0/32.0)) + (-63.0/16.0)) + theta*(t41*(kappa*(kappa*(kappa*(kappa*((19845.0/4.0) - t97) - 6300) + (11025.0/4.0)) + (-945.0/4.0)) + (-315.0/32.0)) + theta*(t65*(kappa*(kappa*(kappa*((19845.0/4.0) - t98) - 4725) + (11025.0/8.0)) + (-945.0/16.0)) + theta*(t63*(kappa*(kappa*((11907.0/4.0) - t97) - 1890) + (2205.0/8.0)) + theta*(t94*(kappa*((3969.0/4.0) - t96) - 315) + theta*(-(45.0/2.0)*t184 + t92*((567.0/4.0) - t95)))))))))
        K_4_1 = -t198*t38*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t99 + (-2835.0/16.0)) + (945.0/4.0)) + (-2205.0/32.0)) + (-945.0/64.0)) + (-945.0/128.0)) + (-315.0/64.0)) + (-945.0/256.0)) + (-2835.0/1024.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t100 + (-19845.0/16.0)) + (2835.0/2.0)) + (-11025.0/32.0)) + (-945.0/16.0)) + (-2835.0/128.0)) + (-315.0/32.0)) + (-945.0/256.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*(t101 + (-59535.0/16.0)) + (14175.0/4.0)) + (-11025.0/16.0)) + (-2835.0/32.0)) + (-2835.0/128.0)) + (-315.0/64.0)) + theta*(t41*(kappa*(kappa*(kappa*(kappa*(t102 + (-99225.0/16.0)) + 4725) + (-11025.0/16.0)) + (-945.0/16.0)) + (-945.0/128.0)) + theta*(t65*(kappa*(kappa*(kappa*(t103 + (-99225.0/16.0)) + (14175.0/4.0)) + (-11025.0/32.0)) + (-945.0/64.0)) + theta*(t63*(kappa*(kappa*(t102 + (-59535.0/16.0)) + (2835.0/2.0)) + (-2205.0/32.0)) + theta*(t94*(kappa*(t101 + (-19845.0/16.0)) + (945.0/4.0)) + theta*(((315.0/8.0))*t184 + t92*(t100 + (-2835.0/16.0))))))))))
        K_4_2 = -t199*t59*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((2835.0/32.0) - t105) + (-315.0/8.0)) + (-735.0/64.0)) + (-945.0/128.0)) + (-1575.0/256.0)) + (-735.0/128.0)) + (-2835.0/512.0)) + (-10395.0/2048.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((19845.0/32.0) - t73) + (-945.0/4.0)) + (-3675.0/64.0)) + (-945.0/32.0)) + (-4725.0/256.0)) + (-735.0/64.0)) + (-2835.0/512.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*((59535.0/32.0) - t106) + (-4725.0/8.0)) + (-3675.0/32.0)) + (-2835.0/64.0)) + (-4725.0/256.0)) + (-735.0/128.0)) + theta*(t41*(kappa*(kappa*(kappa*(kappa*((99225.0/32.0) - t107) + (-1575.0/2.0)) + (-3675.0/32.0)) + (-945.0/32.0)) + (-1575.0/256.0)) + theta*(t65*(kappa*(kappa*(kappa*((99225.0/32.0) - t108) + (-4725.0/8.0)) + (-3675.0/64.0)) + (-945.0/128.0)) + theta*(t63*(kappa*(kappa*((59535.0/32.0) - t107) + (-945.0/4.0)) + (-735.0/64.0)) + theta*(t94*(kappa*((19845.0/32.0) - t106) + (-315.0/8.0)) + theta*(-(525.0/16.0)*t184 + t92*((2835.0/32.0) - t73)))))))))
        K_4_3 = -t200*t87*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t109 + (-2835.0/256.0)) + (-315.0/64.0)) + (-2205.0/512.0)) + (-4725.0/1024.0)) + (-11025.0/2048.0)) + (-6615.0/1024.0)) + (-31185.0/4096.0)) + (-135135.0/16384.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t110 + (-19845.0/256.0)) + (-945.0/32.0)) + (-11025.0/512.0)) + (-4725.0/256.0)) + (-33075.0/2048.0)) + (-6615.0/512.0)) + (-31185.0/4096.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*(t111 + (-59535.0/256.0)) + (-4725.0/64.0)) + (-11025.0/256.0)) + (-14175.0/512.0)) + (-33075.0/2048.0)) + (-6615.0/1024.0)) + theta*(t41*(kappa*(kappa*(kappa*(kappa*(t112 + (-99225.0/256.0)) + (-1575.0/16.0)) + (-11025.0/256.0)) + (-4725.0/256.0)) + (-11025.0/2048.0)) + theta*(t65*(kappa*(kappa*(kappa*(t113 + (-99225.0/256.0)) + (-4725.0/64.0)) + (-11025.0/512.0)) + (-4725.0/1024.0)) + theta*(t63*(kappa*(kappa*(t112 + (-59535.0/256.0)) + (-945.0/32.0)) + (-2205.0/512.0)) + theta*(t94*(kappa*(t111 + (-19845.0/256.0)) + (-315.0/64.0)) + theta*(((1575.0/128.0))*t184 + t92*(t110 + (-2835.0/256.0))))))))))
        K_4_4 = -t119*t201*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(-t114 + (-567.0/512.0)) + (-189.0/128.0)) + (-2205.0/1024.0)) + (-6615.0/2048.0)) + (-19845.0/4096.0)) + (-14553.0/2048.0)) + (-81081.0/8192.0)) + (-405405.0/32768.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(-t115 + (-3969.0/512.0)) + (-567.0/64.0)) + (-11025.0/1024.0)) + (-6615.0/512.0)) + (-59535.0/4096.0)) + (-14553.0/1024.0)) + (-81081.0/8192.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*(-t116 + (-11907.0/512.0)) + (-2835.0/128.0)) + (-11025.0/512.0)) + (-19845.0/1024.0)) + (-59535.0/4096.0)) + (-14553.0/2048.0)) + theta*(t41*(kappa*(kappa*(kappa*(kappa*(-t117 + (-19845.0/512.0)) + (-945.0/32.0)) + (-11025.0/512.0)) + (-6615.0/512.0)) + (-19845.0/4096.0)) + theta*(t65*(kappa*(kappa*(kappa*(-t118 + (-19845.0/512.0)) + (-2835.0/128.0)) + (-11025.0/1024.0)) + (-6615.0/2048.0)) + theta*(t63*(kappa*(kappa*(-t117 + (-11907.0/512.0)) + (-567.0/64.0)) + (-2205.0/1024.0)) + theta*(t94*(kappa*(-t116 + (-3969.0/512.0)) + (-189.0/128.0)) + theta*(-t186 + t92*(-t115 + (-567.0/512.0))))))))))
        K_5_0 = -t197*t38*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t125 + (-1089.0/4.0)) + (3465.0/4.0)) + (-10395.0/8.0)) + (3465.0/4.0)) + (-4851.0/32.0)) + (-693.0/32.0)) + (-495.0/64.0)) + (-495.0/128.0)) + (-1155.0/512.0)) + (-693.0/512.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t126 + (-9801.0/4.0)) + 6930) + (-72765.0/8.0)) + (10395.0/2.0)) + (-24255.0/32.0)) + (-693.0/8.0)) + (-1485.0/64.0)) + (-495.0/64.0)) + (-1155.0/512.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t127 - 9801) + 24255) + (-218295.0/8.0)) + (51975.0/4.0)) + (-24255.0/16.0)) + (-2079.0/16.0)) + (-1485.0/64.0)) + (-495.0/128.0)) + theta*(t41*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t128 - 22869) + 48510) + (-363825.0/8.0)) + 17325) + (-24255.0/16.0)) + (-693.0/8.0)) + (-495.0/64.0)) + theta*(t65*(kappa*(kappa*(kappa*(kappa*(kappa*(t129 + (-68607.0/2.0)) + (121275.0/2.0)) + (-363825.0/8.0)) + (51975.0/4.0)) + (-24255.0/32.0)) + (-693.0/32.0)) + theta*(t63*(kappa*(kappa*(kappa*(kappa*(t130 + (-68607.0/2.0)) + 48510) + (-218295.0/8.0)) + (10395.0/2.0)) + (-4851.0/32.0)) + theta*(t94*(kappa*(kappa*(kappa*(t129 - 22869) + 24255) + (-72765.0/8.0)) + (3465.0/4.0)) + theta*(t92*(kappa*(kappa*(t128 - 9801) + 6930) + (-10395.0/8.0)) + theta*(t124*(kappa*(t127 + (-9801.0/4.0)) + (3465.0/4.0)) + theta*(t123*(t126 + (-1089.0/4.0)) + 33*t191))))))))))
        K_5_1 = -t198*t59*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((7623.0/16.0) - t131) + (-17325.0/16.0)) + (31185.0/32.0)) + (-3465.0/16.0)) + (-4851.0/128.0)) + (-2079.0/128.0)) + (-2475.0/256.0)) + (-3465.0/512.0)) + (-10395.0/2048.0)) + (-7623.0/2048.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((68607.0/16.0) - t132) + (-17325.0/2.0)) + (218295.0/32.0)) + (-10395.0/8.0)) + (-24255.0/128.0)) + (-2079.0/32.0)) + (-7425.0/256.0)) + (-3465.0/256.0)) + (-10395.0/2048.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((68607.0/4.0) - t133) + (-121275.0/4.0)) + (654885.0/32.0)) + (-51975.0/16.0)) + (-24255.0/64.0)) + (-6237.0/64.0)) + (-7425.0/256.0)) + (-3465.0/512.0)) + theta*(t41*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((160083.0/4.0) - t134) + (-121275.0/2.0)) + (1091475.0/32.0)) + (-17325.0/4.0)) + (-24255.0/64.0)) + (-2079.0/32.0)) + (-2475.0/256.0)) + theta*(t65*(kappa*(kappa*(kappa*(kappa*(kappa*((480249.0/8.0) - t135) + (-606375.0/8.0)) + (1091475.0/32.0)) + (-51975.0/16.0)) + (-24255.0/128.0)) + (-2079.0/128.0)) + theta*(t63*(kappa*(kappa*(kappa*(kappa*((480249.0/8.0) - t136) + (-121275.0/2.0)) + (654885.0/32.0)) + (-10395.0/8.0)) + (-4851.0/128.0)) + theta*(t94*(kappa*(kappa*(kappa*((160083.0/4.0) - t135) + (-121275.0/4.0)) + (218295.0/32.0)) + (-3465.0/16.0)) + theta*(t92*(kappa*(kappa*((68607.0/4.0) - t134) + (-17325.0/2.0)) + (31185.0/32.0)) + theta*(t124*(kappa*((68607.0/16.0) - t133) + (-17325.0/16.0)) + theta*(t123*((7623.0/16.0) - t132) - (297.0/4.0)*t191))))))))))
        K_5_2 = -t199*t87*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t137 + (-12705.0/32.0)) + (17325.0/32.0)) + (-10395.0/64.0)) + (-1155.0/32.0)) + (-4851.0/256.0)) + (-3465.0/256.0)) + (-5775.0/512.0)) + (-10395.0/1024.0)) + (-38115.0/4096.0)) + (-33033.0/4096.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t138 + (-114345.0/32.0)) + (17325.0/4.0)) + (-72765.0/64.0)) + (-3465.0/16.0)) + (-24255.0/256.0)) + (-3465.0/64.0)) + (-17325.0/512.0)) + (-10395.0/512.0)) + (-38115.0/4096.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t139 + (-114345.0/8.0)) + (121275.0/8.0)) + (-218295.0/64.0)) + (-17325.0/32.0)) + (-24255.0/128.0)) + (-10395.0/128.0)) + (-17325.0/512.0)) + (-10395.0/1024.0)) + theta*(t41*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t140 + (-266805.0/8.0)) + (121275.0/4.0)) + (-363825.0/64.0)) + (-5775.0/8.0)) + (-24255.0/128.0)) + (-3465.0/64.0)) + (-5775.0/512.0)) + theta*(t65*(kappa*(kappa*(kappa*(kappa*(kappa*(t141 + (-800415.0/16.0)) + (606375.0/16.0)) + (-363825.0/64.0)) + (-17325.0/32.0)) + (-24255.0/256.0)) + (-3465.0/256.0)) + theta*(t63*(kappa*(kappa*(kappa*(kappa*(t142 + (-800415.0/16.0)) + (121275.0/4.0)) + (-218295.0/64.0)) + (-3465.0/16.0)) + (-4851.0/256.0)) + theta*(t94*(kappa*(kappa*(kappa*(t141 + (-266805.0/8.0)) + (121275.0/8.0)) + (-72765.0/64.0)) + (-1155.0/32.0)) + theta*(t92*(kappa*(kappa*(t140 + (-114345.0/8.0)) + (17325.0/4.0)) + (-10395.0/64.0)) + theta*(t124*(kappa*(t139 + (-114345.0/32.0)) + (17325.0/32.0)) + theta*(t123*(t138 + (-12705.0/32.0)) + ((693.0/8.0))*t191))))))))))
        K_5_3 = -t119*t200*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((38115.0/256.0) - t144) + (-17325.0/256.0)) + (-10395.0/512.0)) + (-3465.0/256.0)) + (-24255.0/2048.0)) + (-24255.0/2048.0)) + (-51975.0/4096.0)) + (-114345.0/8192.0)) + (-495495.0/32768.0)) + (-495495.0/32768.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((343035.0/256.0) - t145) + (-17325.0/32.0)) + (-72765.0/512.0)) + (-10395.0/128.0)) + (-121275.0/2048.0)) + (-24255.0/512.0)) + (-155925.0/4096.0)) + (-114345.0/4096.0)) + (-495495.0/32768.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((343035.0/64.0) - t146) + (-121275.0/64.0)) + (-218295.0/512.0)) + (-51975.0/256.0)) + (-121275.0/1024.0)) + (-72765.0/1024.0)) + (-155925.0/4096.0)) + (-114345.0/8192.0)) + theta*(t41*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*((800415.0/64.0) - t147) + (-121275.0/32.0)) + (-363825.0/512.0)) + (-17325.0/64.0)) + (-121275.0/1024.0)) + (-24255.0/512.0)) + (-51975.0/4096.0)) + theta*(t65*(kappa*(kappa*(kappa*(kappa*(kappa*((2401245.0/128.0) - t148) + (-606375.0/128.0)) + (-363825.0/512.0)) + (-51975.0/256.0)) + (-121275.0/2048.0)) + (-24255.0/2048.0)) + theta*(t63*(kappa*(kappa*(kappa*(kappa*((2401245.0/128.0) - t149) + (-121275.0/32.0)) + (-218295.0/512.0)) + (-10395.0/128.0)) + (-24255.0/2048.0)) + theta*(t94*(kappa*(kappa*(kappa*((800415.0/64.0) - t148) + (-121275.0/64.0)) + (-72765.0/512.0)) + (-3465.0/256.0)) + theta*(t92*(kappa*(kappa*((343035.0/64.0) - t147) + (-17325.0/32.0)) + (-10395.0/512.0)) + theta*(t124*(kappa*((343035.0/256.0) - t146) + (-17325.0/256.0)) + theta*(t123*((38115.0/256.0) - t145) - (3465.0/64.0)*t191))))))))))
        K_5_4 = -t150*t201*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t151 + (-7623.0/512.0)) + (-3465.0/512.0)) + (-6237.0/1024.0)) + (-3465.0/512.0)) + (-33957.0/4096.0)) + (-43659.0/4096.0)) + (-114345.0/8192.0)) + (-297297.0/16384.0)) + (-1486485.0/65536.0)) + (-1684683.0/65536.0)) + theta*(t23*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t152 + (-68607.0/512.0)) + (-3465.0/64.0)) + (-43659.0/1024.0)) + (-10395.0/256.0)) + (-169785.0/4096.0)) + (-43659.0/1024.0)) + (-343035.0/8192.0)) + (-297297.0/8192.0)) + (-1486485.0/65536.0)) + theta*(t43*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t153 + (-68607.0/128.0)) + (-24255.0/128.0)) + (-130977.0/1024.0)) + (-51975.0/512.0)) + (-169785.0/2048.0)) + (-130977.0/2048.0)) + (-343035.0/8192.0)) + (-297297.0/16384.0)) + theta*(t41*(kappa*(kappa*(kappa*(kappa*(kappa*(kappa*(t154 + (-160083.0/128.0)) + (-24255.0/64.0)) + (-218295.0/1024.0)) + (-17325.0/128.0)) + (-169785.0/2048.0)) + (-43659.0/1024.0)) + (-114345.0/8192.0)) + theta*(t65*(kappa*(kappa*(kappa*(kappa*(kappa*(t155 + (-480249.0/256.0)) + (-121275.0/256.0)) + (-218295.0/1024.0)) + (-51975.0/512.0)) + (-169785.0/4096.0)) + (-43659.0/4096.0)) + theta*(t63*(kappa*(kappa*(kappa*(kappa*(t156 + (-480249.0/256.0)) + (-24255.0/64.0)) + (-130977.0/1024.0)) + (-10395.0/256.0)) + (-33957.0/4096.0)) + theta*(t94*(kappa*(kappa*(kappa*(t155 + (-160083.0/128.0)) + (-24255.0/128.0)) + (-43659.0/1024.0)) + (-3465.0/512.0)) + theta*(t92*(kappa*(kappa*(t154 + (-68607.0/128.0)) + (-3465.0/64.0)) + (-6237.0/1024.0)) + theta*(t124*(kappa*(t153 + (-68607.0/512.0)) + (-3465.0/512.0)) + theta*(t123*(t152 + (-7623.0/512.0)) + ((2079.0/128.0))*t191))))))))))
        G_0_0 = -t20*(t205*(t204*((57.0/2.0) - t203) + (-133.0/4.0)) + t205*(t204*(t203 + (3.0/2.0)) + (-3.0/4.0)))
        G_0_1 = -t20*(t207*(t204*(-t206 + (-21.0/8.0)) + (-9.0/16.0)) + t207*(t204*(t206 + (-75.0/8.0)) + (233.0/16.0)))
        G_0_2 = -t20*(t209*(t204*(-t208 + (-13.0/16.0)) + (-15.0/32.0)) + t209*(t204*(t208 + (-31.0/16.0)) + (119.0/32.0)))
        G_0_3 = -t20*(t211*(t204*(-t210 + (-57.0/128.0)) + (-105.0/256.0)) + t211*(t204*(t210 + (-111.0/128.0)) + (505.0/256.0)))
        G_0_4 = -t20*(t213*(t204*(-t212 + (-75.0/256.0)) + (-189.0/512.0)) + t213*(t204*(t212 + (-129.0/256.0)) + (677.0/512.0)))
        G_1_0 = -t20*(t207*(t204*(t204*(t204*(90 - t214) - 30) + (-15.0/4.0)) + (-15.0/16.0)) + t207*(t204*(t204*(t204*(t214 - 410) + 702) + (-1953.0/4.0)) + (2287.0/16.0))) - t44
        G_1_1 = -t20*(t209*(t204*(t204*(t204*((765.0/2.0) - t215) + (-1641.0/2.0)) + (12825.0/16.0)) + (-25509.0/64.0)) + t209*(t204*(t204*(t204*(t215 + (15.0/2.0)) + (-15.0/2.0)) + (-45.0/16.0)) + (-75.0/64.0)))
        G_1_2 = -t20*(t211*(t204*(t204*(t204*(-t216 + (-55.0/4.0)) + (-15.0/4.0)) + (-75.0/32.0)) + (-175.0/128.0)) + t211*(t204*(t204*(t204*(t216 + (-305.0/4.0)) + (783.0/4.0)) + (-7821.0/32.0)) + (21615.0/128.0)))
        G_1_3 = -t20*(t213*(t204*(t204*(t204*(-t217 + (-105.0/32.0)) + (-75.0/32.0)) + (-525.0/256.0)) + (-1575.0/1024.0)) + t213*(t204*(t204*(t204*(t217 + (-355.0/32.0)) + (1059.0/32.0)) + (-12831.0/256.0)) + (45015.0/1024.0)))
        G_1_4 = -t20*(t219*(t204*(t204*(t204*(-t218 + (-93.0/64.0)) + (-105.0/64.0)) + (-945.0/512.0)) + (-3465.0/2048.0)) + t219*(t204*(t204*(t204*(t218 + (-243.0/64.0)) + (825.0/64.0)) + (-11727.0/512.0)) + (49641.0/2048.0)))
        G_2_0 = -t20*(t209*(t204*(t204*(t204*(t204*(t204*(3976 - t220) - 8844) + 9043) + (-9677.0/2.0)) + (18987.0/16.0)) + (-2341.0/32.0)) + t209*(t204*(t204*(t204*(t204*(t204*(t220 - 1512) + 1260) - 175) + (-35.0/2.0)) + (-63.0/16.0)) + (-35.0/32.0)))
        G_2_1 = -t20*(t211*(t204*(t204*(t204*(t204*(t204*(910 - t221) - 315) + (-175.0/4.0)) + (-105.0/8.0)) + (-315.0/64.0)) + (-245.0/128.0)) + t211*(t204*(t204*(t204*(t204*(t204*(t221 - 5950) + 15915) + (-84105.0/4.0)) + (127497.0/8.0)) + (-430125.0/64.0)) + (171045.0/128.0))) - t70
        G_2_2 = -t20*(t213*(t204*(t204*(t204*(t204*(t204*(3465 - t222) + (-21615.0/2.0)) + (139595.0/8.0)) + (-272481.0/16.0)) + (1292499.0/128.0)) + (-868505.0/256.0)) + t213*(t204*(t204*(t204*(t204*(t204*(t222 + 35) + (-105.0/2.0)) + (-175.0/8.0)) + (-175.0/16.0)) + (-735.0/128.0)) + (-735.0/256.0)))
        G_2_3 = -t20*(t219*(t204*(t204*(t204*(t204*(t204*(-t223 + (-525.0/8.0)) + (-315.0/16.0)) + (-875.0/64.0)) + (-1225.0/128.0)) + (-6615.0/1024.0)) + (-8085.0/2048.0)) + t219*(t204*(t204*(t204*(t204*(t204*(t223 + (-3955.0/8.0)) + (28155.0/16.0)) + (-214485.0/64.0)) + (510537.0/128.0)) + (-3101481.0/1024.0)) + (2898005.0/2048.0)))
        G_2_4 = -t20*(t225*(t204*(t204*(t204*(t204*(t204*(-t224 + (-203.0/16.0)) + (-315.0/32.0)) + (-1225.0/128.0)) + (-2205.0/256.0)) + (-14553.0/2048.0)) + (-21021.0/4096.0)) + t225*(t204*(t204*(t204*(t204*(t204*(t224 + (-889.0/16.0)) + (7107.0/32.0)) + (-62315.0/128.0)) + (174669.0/256.0)) + (-1288707.0/2048.0)) + (1529605.0/4096.0)))
        G_3_0 = -t20*(t211*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(15264 - t226) - 20160) + 8820) - 945) + (-315.0/4.0)) + (-63.0/4.0)) + (-135.0/32.0)) + (-315.0/256.0)) + t211*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t226 - 31392) + 85696) - 115860) + 90225) + (-157485.0/4.0)) + (33279.0/4.0)) + (-15201.0/32.0)) + (-5445.0/256.0)))
        G_3_1 = -t20*(t213*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(64008 - t227) - 204176) + 338625) + (-1366335.0/4.0)) + (3384525.0/16.0)) + (-1220829.0/16.0)) + (1740789.0/128.0)) + (-662925.0/1024.0)) + t213*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t227 - 17640) + 15120) - 2205) + (-945.0/4.0)) + (-945.0/16.0)) + (-315.0/16.0)) + (-945.0/128.0)) + (-2835.0/1024.0)))
        G_3_2 = -t104 - t20*(t219*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(7140 - t228) - 2520) + (-735.0/2.0)) + (-945.0/8.0)) + (-1575.0/32.0)) + (-735.0/32.0)) + (-2835.0/256.0)) + (-10395.0/2048.0)) + t219*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t228 - 60900) + 222040) + (-871185.0/2.0)) + (4306705.0/8.0)) + (-13781625.0/32.0)) + (7023215.0/32.0)) + (-17048125.0/256.0)) + (20547035.0/2048.0)))
        G_3_3 = -t20*(t225*(t204*(t204*(t204*(t204*(t204*(t204*(t204*((51345.0/2.0) - t229) - 105245) + (3810345.0/16.0)) + (-22263195.0/64.0)) + (87131525.0/256.0)) + (-57182865.0/256.0)) + (195073725.0/2048.0)) + (-396175745.0/16384.0)) + t225*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t229 + (315.0/2.0)) - 315) + (-2205.0/16.0)) + (-4725.0/64.0)) + (-11025.0/256.0)) + (-6615.0/256.0)) + (-31185.0/2048.0)) + (-135135.0/16384.0)))
        G_3_4 = -t20*(t231*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(-t230 + (-1197.0/4.0)) + (-189.0/2.0)) + (-2205.0/32.0)) + (-6615.0/128.0)) + (-19845.0/512.0)) + (-14553.0/512.0)) + (-81081.0/4096.0)) + (-405405.0/32768.0)) + t231*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t230 + (-11403.0/4.0)) + (25949.0/2.0)) + (-1063755.0/32.0)) + (7164375.0/128.0)) + (-33096035.0/512.0)) + (26501241.0/512.0)) + (-115881423.0/4096.0)) + (327490205.0/32768.0)))
        G_4_0 = -t20*(t213*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(218240 - t232) - 705600) + 1187184) - 1215888) + 766311) + (-565971.0/2.0)) + (420075.0/8.0)) + (-87729.0/32.0)) + (-30681.0/256.0)) + (-6467.0/512.0)) + t213*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t232 - 122496) + 221760) - 166320) + 55440) - 4851) + (-693.0/2.0)) + (-495.0/8.0)) + (-495.0/32.0)) + (-1155.0/256.0)) + (-693.0/512.0)))
        G_4_1 = -t20*(t219*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(205920 - t233) - 277200) + 124740) - 13860) + (-4851.0/4.0)) + (-2079.0/8.0)) + (-2475.0/32.0)) + (-3465.0/128.0)) + (-10395.0/1024.0)) + (-7623.0/2048.0)) + t219*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t233 - 560736) + 2074320) - 4135428) + 5202468) + (-16998909.0/4.0)) + (17794143.0/8.0)) + (-22415685.0/32.0)) + (14414217.0/128.0)) + (-5225301.0/1024.0)) + (-385017.0/2048.0)))
        G_4_2 = -t20*(t225*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(735504 - t234) - 3061800) + 7050078) - 10504410) + (84212751.0/8.0)) + (-114020943.0/16.0)) + (203078435.0/64.0)) + (-221364549.0/256.0)) + (248020815.0/2048.0)) + (-19228447.0/4096.0)) + t225*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t234 - 158928) + 138600) - 20790) - 2310) + (-4851.0/8.0)) + (-3465.0/16.0)) + (-5775.0/64.0)) + (-10395.0/256.0)) + (-38115.0/2048.0)) + (-33033.0/4096.0)))
        G_4_3 = -t143 - t20*(t231*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(48510 - t235) - 17325) + (-10395.0/4.0)) + (-3465.0/4.0)) + (-24255.0/64.0)) + (-24255.0/128.0)) + (-51975.0/512.0)) + (-114345.0/2048.0)) + (-495495.0/16384.0)) + (-495495.0/32768.0)) + t231*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t235 - 510510) + 2360925) + (-24647805.0/4.0)) + (42403305.0/4.0)) + (-804599145.0/64.0)) + (1334627055.0/128.0)) + (-3068515025.0/512.0)) + (4716714345.0/2048.0)) + (-8949658305.0/16384.0)) + (2171364055.0/32768.0)))
        G_4_4 = -t20*(t237*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(168399 - t236) + (-1712655.0/2.0)) + (19977489.0/8.0)) + (-38946663.0/8.0)) + (852778689.0/128.0)) + (-1672328205.0/256.0)) + (4702959645.0/1024.0)) + (-9308660367.0/4096.0)) + (24809702337.0/32768.0)) + (-10124792349.0/65536.0)) + t237*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t204*(t236 + 693) + (-3465.0/2.0)) + (-6237.0/8.0)) + (-3465.0/8.0)) + (-33957.0/128.0)) + (-43659.0/256.0)) + (-114345.0/1024.0)) + (-297297.0/4096.0)) + (-1486485.0/32768.0)) + (-1684683.0/65536.0)))
        gA_0 = t163*(math.pi*chi*t204*t239 - t204*t238*((3.0/8.0) - (9.0/8.0)*alpha)) + 2
        gA_1 = t163*(t240*t242 - t242*(t204*(t204*(((15.0/8.0))*alpha + (15.0/8.0)) + (-15.0/2.0)) + (15.0/4.0)))
        gA_2 = t163*(math.pi*chi*t244*t245 - t238*t244*(t204*(t241*((175.0/8.0) - t243) + (-175.0/8.0)) + (35.0/4.0)))
        gA_3 = t163*(t247*t248 - t247*(t204*(t241*(t204*(((945.0/32.0))*alpha + (-4725.0/32.0)) + (315.0/2.0)) + (-945.0/16.0)) + (315.0/16.0)))
        gA_4 = t163*(t250*t251 - t250*(t204*(t241*(t204*(t204*((20097.0/32.0) - (693.0/8.0)*alpha) + (-17325.0/16.0)) + (10395.0/16.0)) + (-4851.0/32.0)) + (693.0/16.0)))
        gB_0 = t204*t239*t252
        gB_1 = t240*t241*t252
        gB_2 = t244*t245*t252
        gB_3 = t246*t248*t252
        gB_4 = t249*t251*t252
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
