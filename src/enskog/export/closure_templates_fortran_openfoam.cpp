// The Fortran module with MFiX's user hook, and the OpenFOAM v1912 classes, of
// `enskog export closure`.
#include "enskog/export/closure_templates.hpp"

namespace enskog {

namespace {

constexpr const char* kFortranModule = R"(! enskog_closure.f90: the cohesion closure of enskog @VERSION@, from @SOURCE@.
!
!   @FORMULA@
!
! and the solids pressure p_s = n T (1 + 2 (1 + e) phi g0 e^(2w) + P(phi) y3_tail), n = phi / (pi d^3 / 6):
! not eq 30 plus y3, since the spring cancels y3's contact part; y3_tail = Y (2 Z0 - Z0^2 / Z_max).
! @VALIDITY@.
! Units: any consistent set. The functions without suffix use the material the closure was
! fitted with (enskog's reduced units: d = 2, rho_p = 1); the _material ones take d, rho_p
! and the vdW range, e.g. in SI (T = m Theta in J, A in J, K in N/m, lengths in m).
! Fortran 2008 (erfc). Generated code: regenerate with `enskog export closure ... --format
! fortran`, do not edit.
module enskog_closure
  implicit none
  private
  public :: enskog_g0, enskog_contact_time, enskog_y3, enskog_y3_material, enskog_solids_pressure, &
            enskog_solids_pressure_material
  integer, parameter :: dp = kind(1.0d0)
  integer, parameter, public :: enskog_ncoef = @NCOEF@
  real(dp), parameter, public :: enskog_coefficients(enskog_ncoef) = [ &
      @COEFS@ ]
  real(dp), parameter, public :: enskog_bound_fraction = @BETA@
  real(dp), parameter, public :: enskog_diameter = @D@
  real(dp), parameter, public :: enskog_density = @RHO@
  real(dp), parameter, public :: enskog_cohesion_range = @RANGE@
  real(dp), parameter, public :: enskog_length_factor = @LF@
  real(dp), parameter :: pi = 3.14159265358979323846_dp

contains

  ! Carnahan-Starling contact value.
  pure real(dp) function enskog_g0(phi)
    real(dp), intent(in) :: phi
    real(dp) :: u
    u = 1.0_dp - phi
    enskog_g0 = (1.0_dp - 0.5_dp * phi) / (u * u * u)
  end function enskog_g0

  ! Duration of a binary spring-dashpot contact of reduced mass m / 2.
  pure real(dp) function enskog_contact_time(stiffness, restitution, mass)
    real(dp), intent(in) :: stiffness, restitution, mass
    real(dp) :: m_eff, le, eta
    m_eff = 0.5_dp * mass
    le = log(restitution)
    eta = 2.0_dp * sqrt(m_eff * stiffness) * (-le) / sqrt(pi * pi + le * le)
    enskog_contact_time = pi / sqrt(stiffness / m_eff - eta * eta / (4.0_dp * m_eff * m_eff))
  end function enskog_contact_time

  pure real(dp) function enskog_y3_material(phi, hamaker, temperature, stiffness, z0, restitution, diameter, &
                                            density, cohesion_range)
    real(dp), intent(in) :: phi, hamaker, temperature, stiffness, z0, restitution, diameter, density, cohesion_range
    real(dp) :: mass, a, w, s, edge, binary, bound, lc, tail, prefactor, correction
    integer :: k
    mass = density * pi * diameter * diameter * diameter / 6.0_dp
    a = hamaker * enskog_length_factor * diameter / 12.0_dp
    w = a / (z0 * temperature)
    s = (a / (z0 * z0)) / sqrt(2.0_dp * stiffness * temperature)
    edge = exp(2.0_dp * w)
    binary = 2.0_dp - erfc_scaled(s)
    bound = 2.0_dp * (exp(s * s) - 1.0_dp)
    lc = enskog_contact_time(stiffness, restitution, mass) * sqrt(temperature / (pi * mass))
    tail = 2.0_dp * z0 - z0 * z0 / cohesion_range
    prefactor = -(4.0_dp * phi * enskog_g0(phi) * a / (temperature * z0 * z0))
    correction = 0.0_dp
    do k = enskog_ncoef, 1, -1
      correction = correction * phi + enskog_coefficients(k)
    end do
    enskog_y3_material = prefactor * (lc * edge * binary + tail) * correction + &
        enskog_bound_fraction * prefactor * lc * edge * bound
  end function enskog_y3_material

  pure real(dp) function enskog_y3(phi, hamaker, temperature, stiffness, z0, restitution)
    real(dp), intent(in) :: phi, hamaker, temperature, stiffness, z0, restitution
    enskog_y3 = enskog_y3_material(phi, hamaker, temperature, stiffness, z0, restitution, enskog_diameter, &
                                   enskog_density, enskog_cohesion_range)
  end function enskog_y3

  pure real(dp) function enskog_solids_pressure_material(phi, temperature, restitution, hamaker, stiffness, z0, &
                                                         diameter, density, cohesion_range)
    real(dp), intent(in) :: phi, temperature, restitution, hamaker, stiffness, z0, diameter, density, cohesion_range
    real(dp) :: n, a, edge, y_collisions, tail, correction
    integer :: k
    n = phi / (pi * diameter * diameter * diameter / 6.0_dp)
    a = hamaker * enskog_length_factor * diameter / 12.0_dp
    edge = exp(2.0_dp * a / (z0 * temperature))
    y_collisions = 2.0_dp * (1.0_dp + restitution) * phi * enskog_g0(phi) * edge
    tail = -(4.0_dp * phi * enskog_g0(phi) * a / (temperature * z0 * z0)) * (2.0_dp * z0 - z0 * z0 / cohesion_range)
    correction = 0.0_dp
    do k = enskog_ncoef, 1, -1
      correction = correction * phi + enskog_coefficients(k)
    end do
    if (stiffness < 0.0_dp .or. density < 0.0_dp) correction = correction  ! unused: same arguments as y3
    enskog_solids_pressure_material = n * temperature * (1.0_dp + y_collisions + tail * correction)
  end function enskog_solids_pressure_material

  pure real(dp) function enskog_solids_pressure(phi, temperature, restitution, hamaker, stiffness, z0)
    real(dp), intent(in) :: phi, temperature, restitution, hamaker, stiffness, z0
    enskog_solids_pressure = enskog_solids_pressure_material(phi, temperature, restitution, hamaker, stiffness, z0, &
                                                             enskog_diameter, enskog_density, enskog_cohesion_range)
  end function enskog_solids_pressure

end module enskog_closure
)";

// MFiX's user hook for the solids viscosity, second viscosity and pressure, in the shape
// of MFiX's model/usr_properties.f (USR_PROP_Mus(IJK, M)). It needs MFiX's modules, so it
// is not compiled here; enskog_closure.f90 is.
constexpr const char* kMfixHook = R"(!vvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvv!
!  Subroutine: USR_PROP_Mus (enskog @VERSION@, from @SOURCE@)          !
!  Purpose: the solids pressure of enskog's cohesion closure, P_S =    !
!  rho_s eps_s Theta (1 + 2 (1 + e) eps_s g0 + y3), in SI.             !
!  Copy into MFiX's usr_properties.f in place of USR_PROP_Mus, compile !
!  enskog_closure.f90 with the case, set the properties below, and set !
!  MU_s / LAMBDA_s from the closure of your choice.                    !
!^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^!
      SUBROUTINE USR_PROP_Mus(IJK,M)

      use fldvar, only: ep_s, ro_s, theta_m, p_s
      use visc_s, only: mu_s, lambda_s
      use physprop, only: d_p0
      use param1, only: zero
      use enskog_closure, only: enskog_solids_pressure_material
      implicit none

      INTEGER, INTENT(IN) :: IJK
      INTEGER, INTENT(IN) :: M

! The powder's properties in SI: restitution, Hamaker constant (J),
! contact stiffness (N/m), inner cut-off Z0 and vdW range (m).
      DOUBLE PRECISION, PARAMETER :: E_RESTITUTION = 0.9D0
      DOUBLE PRECISION, PARAMETER :: HAMAKER = 1.0D-19
      DOUBLE PRECISION, PARAMETER :: STIFFNESS = 1.0D2
      DOUBLE PRECISION, PARAMETER :: Z0 = 4.0D-10
      DOUBLE PRECISION, PARAMETER :: VDW_RANGE_OVER_D = 0.1D0
      DOUBLE PRECISION, PARAMETER :: PI = 3.14159265358979323846D0
      DOUBLE PRECISION :: DP, MASS

      DP = D_P0(M)
      MASS = RO_S(IJK,M) * PI * DP**3 / 6.0D0
! T = m Theta; the closure's pressure n T (1 + y) is then rho_s eps_s Theta (1 + y).
      P_S(IJK,M) = enskog_solids_pressure_material(EP_S(IJK,M), MASS * THETA_M(IJK,M), E_RESTITUTION, HAMAKER, &
                   STIFFNESS, Z0, DP, RO_S(IJK,M), VDW_RANGE_OVER_D * DP)
      MU_S(IJK,M) = ZERO
      LAMBDA_S(IJK,M) = ZERO
      RETURN
      END SUBROUTINE USR_PROP_Mus
)";

constexpr const char* kOpenFoamPressureH =
    R"(/*---------------------------------------------------------------------------*\
    EnskogCohesive: the solids pressure of enskog's cohesion closure for the
    kineticTheory of OpenFOAM v1912 (granularPressureModel), generated by enskog
    @VERSION@ from @SOURCE@.

        p_s = rho1 alpha1 Theta (1 + 2 (1 + e) alpha1 g0 e^(2w) + P(alpha1) y3_tail),
        y3_tail = -(4 alpha1 g0 a / (T Z0^2)) (2 Z0 - Z0^2 / Z_max), w = a / (Z0 T),

    the solids pressure of enskog's closure (not eq 30 plus y3: the contact spring cancels
    y3's contact part), where y3 is
        @FORMULA@
    with T = m Theta (m = rho1 pi d^3 / 6) and g0 from the radialModel (use
    EnskogCarnahanStarling, the g0 the closure was fitted with). Theta is looked up by the
    name in the optional key Theta (default "Theta.particles").
    @VALIDITY@.
    Coefficients (dictionary EnskogCohesiveCoeffs): hamaker [J], stiffness [N/m],
    z0 [m], cohesionRange [m], d [m]. Generated code, do not edit.
\*---------------------------------------------------------------------------*/

#ifndef EnskogCohesive_H
#define EnskogCohesive_H

#include "granularPressureModel.H"

namespace Foam
{
namespace kineticTheoryModels
{
namespace granularPressureModels
{

class EnskogCohesive
:
    public granularPressureModel
{
    dictionary coeffDict_;
    dimensionedScalar hamaker_;
    dimensionedScalar stiffness_;
    dimensionedScalar z0_;
    dimensionedScalar cohesionRange_;
    dimensionedScalar d_;
    word thetaName_;

    //- The coefficient (or its alpha1 derivative) at one cell or face
    scalar coeffAt
    (
        scalar alpha, scalar g0, scalar g0prime, scalar rho, scalar theta, scalar e, bool prime
    ) const;

    //- coeffAt over the cells and the boundary faces
    tmp<volScalarField> coeffField
    (
        const volScalarField& alpha1,
        const volScalarField& g0,
        const volScalarField& g0prime,
        const volScalarField& rho1,
        const dimensionedScalar& e,
        bool prime
    ) const;

public:

    TypeName("EnskogCohesive");

    EnskogCohesive(const dictionary& dict);

    virtual ~EnskogCohesive();

    tmp<volScalarField> granularPressureCoeff
    (
        const volScalarField& alpha1,
        const volScalarField& g0,
        const volScalarField& rho1,
        const dimensionedScalar& e
    ) const;

    tmp<volScalarField> granularPressureCoeffPrime
    (
        const volScalarField& alpha1,
        const volScalarField& g0,
        const volScalarField& g0prime,
        const volScalarField& rho1,
        const dimensionedScalar& e
    ) const;
};

} // End namespace granularPressureModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif
)";

constexpr const char* kOpenFoamPressureC =
    R"(// EnskogCohesive.C, generated by enskog @VERSION@ from @SOURCE@ (see EnskogCohesive.H).

#include "EnskogCohesive.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace kineticTheoryModels
{
namespace granularPressureModels
{
    defineTypeNameAndDebug(EnskogCohesive, 0);
    addToRunTimeSelectionTable(granularPressureModel, EnskogCohesive, dictionary);
}
}
}

namespace
{
    // c_k of the correction sum_k c_k alpha^k, and the Hamaker convention's length factor
    const Foam::scalar enskogCoefficients[] = {@COEFS@};
    const Foam::label enskogNcoef = @NCOEF@;
    const Foam::scalar enskogLengthFactor = @LF@;
    // beta, for the record: the pressure has no bound-pair term (see EnskogCohesive.H)
    const Foam::scalar enskogBoundFraction = @BETA@;
}

Foam::kineticTheoryModels::granularPressureModels::EnskogCohesive::EnskogCohesive
(
    const dictionary& dict
)
:
    granularPressureModel(dict),
    coeffDict_(dict.optionalSubDict(typeName + "Coeffs")),
    hamaker_("hamaker", dimEnergy, coeffDict_),
    stiffness_("stiffness", dimMass/sqr(dimTime), coeffDict_),
    z0_("z0", dimLength, coeffDict_),
    cohesionRange_("cohesionRange", dimLength, coeffDict_),
    d_("d", dimLength, coeffDict_),
    thetaName_(coeffDict_.getOrDefault<word>("Theta", "Theta.particles"))
{}

Foam::kineticTheoryModels::granularPressureModels::EnskogCohesive::~EnskogCohesive()
{}

Foam::scalar Foam::kineticTheoryModels::granularPressureModels::EnskogCohesive::coeffAt
(
    scalar alpha, scalar g0, scalar g0prime, scalar rho, scalar theta, scalar e, bool prime
) const
{
    using constant::mathematical::pi;
    const scalar d = d_.value();
    const scalar z0 = z0_.value();
    const scalar mass = rho*pi*d*d*d/6.0;
    const scalar T = mass*theta;
    scalar edge = 1.0;
    scalar tail = 0.0;
    if (T > VSMALL && alpha > 0.0)
    {
        const scalar a = hamaker_.value()*enskogLengthFactor*d/12.0;
        edge = exp(min(2.0*a/(z0*T), 300.0));
        tail = -(4.0*alpha*g0*a/(T*z0*z0))*(2.0*z0 - z0*z0/cohesionRange_.value());
    }
    scalar P = 0.0;
    scalar dP = 0.0;
    for (label k = enskogNcoef - 1; k >= 0; --k)
    {
        dP = dP*alpha + P;
        P = P*alpha + enskogCoefficients[k];
    }
    if (!prime)
    {
        return rho*alpha*(1.0 + 2.0*(1.0 + e)*alpha*g0*edge + tail*P);
    }
    // d/d alpha of rho alpha (1 + 2 (1 + e) alpha g0 E + alpha g0 Q P) at fixed Theta, with
    // tail = alpha g0 Q.
    const scalar gRatio = g0 > VSMALL ? g0prime/g0 : 0.0;
    return rho*
    (
        1.0 + 2.0*(1.0 + e)*edge*(2.0*alpha*g0 + alpha*alpha*g0prime)
      + tail*(2.0*P + alpha*P*gRatio + alpha*dP)
    );
}

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::granularPressureModels::EnskogCohesive::coeffField
(
    const volScalarField& alpha1,
    const volScalarField& g0,
    const volScalarField& g0prime,
    const volScalarField& rho1,
    const dimensionedScalar& e,
    bool prime
) const
{
    const volScalarField& Theta = alpha1.db().lookupObject<volScalarField>(thetaName_);
    tmp<volScalarField> tc
    (
        volScalarField::New("EnskogCohesiveCoeff", alpha1.mesh(), dimensionedScalar(rho1.dimensions(), Zero))
    );
    volScalarField& c = tc.ref();
    forAll(c, celli)
    {
        c[celli] = coeffAt(alpha1[celli], g0[celli], g0prime[celli], rho1[celli], Theta[celli], e.value(), prime);
    }
    volScalarField::Boundary& cb = c.boundaryFieldRef();
    forAll(cb, patchi)
    {
        forAll(cb[patchi], facei)
        {
            cb[patchi][facei] = coeffAt
            (
                alpha1.boundaryField()[patchi][facei],
                g0.boundaryField()[patchi][facei],
                g0prime.boundaryField()[patchi][facei],
                rho1.boundaryField()[patchi][facei],
                Theta.boundaryField()[patchi][facei],
                e.value(),
                prime
            );
        }
    }
    return tc;
}

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::granularPressureModels::EnskogCohesive::granularPressureCoeff
(
    const volScalarField& alpha1,
    const volScalarField& g0,
    const volScalarField& rho1,
    const dimensionedScalar& e
) const
{
    return coeffField(alpha1, g0, g0, rho1, e, false);  // g0prime is not used here
}

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::granularPressureModels::EnskogCohesive::granularPressureCoeffPrime
(
    const volScalarField& alpha1,
    const volScalarField& g0,
    const volScalarField& g0prime,
    const volScalarField& rho1,
    const dimensionedScalar& e
) const
{
    return coeffField(alpha1, g0, g0prime, rho1, e, true);
}
)";

constexpr const char* kOpenFoamRadialH =
    R"(/*---------------------------------------------------------------------------*\
    EnskogCarnahanStarling: the g0 enskog's closure was fitted with,
    g0 = (1 - alpha/2) / (1 - alpha)^3, as a radialModel of OpenFOAM v1912's
    kineticTheory (generated by enskog @VERSION@). Generated code, do not edit.
\*---------------------------------------------------------------------------*/

#ifndef EnskogCarnahanStarling_H
#define EnskogCarnahanStarling_H

#include "radialModel.H"

namespace Foam
{
namespace kineticTheoryModels
{
namespace radialModels
{

class EnskogCarnahanStarling
:
    public radialModel
{
public:

    TypeName("EnskogCarnahanStarling");

    EnskogCarnahanStarling(const dictionary& coeffDict);

    virtual ~EnskogCarnahanStarling();

    tmp<volScalarField> g0
    (
        const volScalarField& alpha,
        const dimensionedScalar& alphaMinFriction,
        const dimensionedScalar& alphaMax
    ) const;

    tmp<volScalarField> g0prime
    (
        const volScalarField& alpha,
        const dimensionedScalar& alphaMinFriction,
        const dimensionedScalar& alphaMax
    ) const;
};

} // End namespace radialModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif
)";

constexpr const char* kOpenFoamRadialC =
    R"(// EnskogCarnahanStarling.C, generated by enskog @VERSION@ (see EnskogCarnahanStarling.H).

#include "EnskogCarnahanStarling.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace kineticTheoryModels
{
namespace radialModels
{
    defineTypeNameAndDebug(EnskogCarnahanStarling, 0);
    addToRunTimeSelectionTable(radialModel, EnskogCarnahanStarling, dictionary);
}
}
}

Foam::kineticTheoryModels::radialModels::EnskogCarnahanStarling::EnskogCarnahanStarling
(
    const dictionary& coeffDict
)
:
    radialModel(coeffDict)
{}

Foam::kineticTheoryModels::radialModels::EnskogCarnahanStarling::~EnskogCarnahanStarling()
{}

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::radialModels::EnskogCarnahanStarling::g0
(
    const volScalarField& alpha,
    const dimensionedScalar& alphaMinFriction,
    const dimensionedScalar& alphaMax
) const
{
    return (1.0 - 0.5*alpha)/pow3(1.0 - alpha);
}

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::radialModels::EnskogCarnahanStarling::g0prime
(
    const volScalarField& alpha,
    const dimensionedScalar& alphaMinFriction,
    const dimensionedScalar& alphaMax
) const
{
    return (2.5 - alpha)/pow4(1.0 - alpha);
}
)";

constexpr const char* kOpenFoamMakeFiles = R"(EnskogCohesive.C
EnskogCarnahanStarling.C

LIB = $(FOAM_USER_LIBBIN)/libenskogClosure
)";

constexpr const char* kOpenFoamMakeOptions = R"(EXE_INC = \
    -I$(LIB_SRC)/finiteVolume/lnInclude \
    -I$(LIB_SRC)/meshTools/lnInclude \
    -I$(LIB_SRC)/transportModels/compressible/lnInclude \
    -I$(LIB_SRC)/thermophysicalModels/basic/lnInclude \
    -I$(LIB_SRC)/TurbulenceModels/turbulenceModels/lnInclude \
    -I$(LIB_SRC)/TurbulenceModels/compressible/lnInclude \
    -I$(FOAM_SOLVERS)/multiphase/twoPhaseEulerFoam/twoPhaseSystem/lnInclude \
    -I$(FOAM_SOLVERS)/multiphase/twoPhaseEulerFoam/phaseCompressibleTurbulenceModels/lnInclude

LIB_LIBS = \
    -lfiniteVolume \
    -lmeshTools
)";

}  // namespace

ClosureCode closure_code_fortran(const ClosureTemplateValues& v) {
  return {{{"enskog_closure.f90", fill_closure_template(kFortranModule, v, ", &\n      ", "_dp")},
           {"usr_properties_enskog.f", fill_closure_template(kMfixHook, v, ", ")}}};
}

ClosureCode closure_code_openfoam(const ClosureTemplateValues& v) {
  return {{{"EnskogCohesive.H", fill_closure_template(kOpenFoamPressureH, v, ", ")},
           {"EnskogCohesive.C", fill_closure_template(kOpenFoamPressureC, v, ", ")},
           {"EnskogCarnahanStarling.H", fill_closure_template(kOpenFoamRadialH, v, ", ")},
           {"EnskogCarnahanStarling.C", fill_closure_template(kOpenFoamRadialC, v, ", ")},
           {"Make/files", kOpenFoamMakeFiles},
           {"Make/options", kOpenFoamMakeOptions}}};
}

}  // namespace enskog
