/*---------------------------------------------------------------------------*\
  seaprop: a regular Stokes wave (first or second order) on a uniform
  current, in the frame of a propeller that the current flows past.
  Header-only, C++11, no OpenFOAM types: the waveCurrentInlet boundary
  conditions use it, and a plain unit test checks it.
-------------------------------------------------------------------------------
    The wave runs along +x with the current U_c (head seas seen from a ship
    advancing along -x at U_c through still water). Relative to the water it
    is the textbook Stokes wave of intrinsic frequency omega_0, wavenumber k
    and depth h, omega_0^2 = g k tanh(k h) (Dean & Dalrymple 1991, Eqs. 4.32,
    11.11-11.16); in this frame its phase is

        theta = k x - omega_e t + phi,   omega_e = omega_0 + k U_c

    (the encounter frequency). With A = H/2, s = z + h the height above the
    bottom and z from the still water level:

        eta = A cos(theta) + [k A^2 cosh(kh) (2 + cosh 2kh) / (4 sinh^3 kh)] cos(2 theta)
        u   = U_c + A omega_0 cosh(k s)/sinh(kh) cos(theta)
                  + (3/4) k A^2 omega_0 cosh(2 k s)/sinh^4(kh) cos(2 theta)
        w   =       A omega_0 sinh(k s)/sinh(kh) sin(theta)
                  + (3/4) k A^2 omega_0 sinh(2 k s)/sinh^4(kh) sin(2 theta)

    the second-order terms only for order 2. A ramp multiplies A by
    min(t/rampTime, 1). Above the free surface the velocity is U_c (the air
    moving with the stream).
\*---------------------------------------------------------------------------*/

#ifndef seapropStokesWaveCurrent_H
#define seapropStokesWaveCurrent_H

#include <algorithm>
#include <cmath>

namespace seapropWaves
{

struct StokesWaveCurrent
{
    double height = 0;          // H [m]
    double wavelength = 0;      // lambda [m]
    double depth = 0;           // h [m]
    double current = 0;         // U_c along +x [m/s]
    double stillWaterLevel = 0; // z of the still water surface [m]
    double rampTime = 0;        // [s]; 0: no ramp
    double phase = 0;           // phi [rad]
    int order = 2;              // 1 or 2
    double gravity = 9.81;

    double wavenumber() const { return 2*M_PI/wavelength; }

    //- omega_0 from the finite-depth dispersion relation
    double intrinsicFrequency() const
    {
        const double k = wavenumber();
        return std::sqrt(gravity*k*std::tanh(k*depth));
    }

    double encounterFrequency() const
    {
        return intrinsicFrequency() + wavenumber()*current;
    }

    double amplitude(const double t) const
    {
        const double ramp = rampTime > 0 ? std::min(t/rampTime, 1.0) : 1.0;
        return 0.5*height*std::max(ramp, 0.0);
    }

    double theta(const double x, const double t) const
    {
        return wavenumber()*x - encounterFrequency()*t + phase;
    }

    //- Free-surface elevation above the still water level [m]
    double elevation(const double x, const double t) const
    {
        const double a = amplitude(t), k = wavenumber(), kh = k*depth;
        const double th = theta(x, t);
        double eta = a*std::cos(th);
        if (order >= 2)
        {
            const double sh = std::sinh(kh);
            eta += k*a*a*std::cosh(kh)*(2 + std::cosh(2*kh))/(4*sh*sh*sh)
                  *std::cos(2*th);
        }
        return eta;
    }

    //- Velocity (u, w) at (x, z) in the water, z absolute; above the
    //  surface the current alone
    void velocity(const double x, const double z, const double t, double& u, double& w) const
    {
        u = current;
        w = 0;
        if (z > stillWaterLevel + elevation(x, t)) return;
        const double a = amplitude(t), k = wavenumber(), kh = k*depth;
        const double omega0 = intrinsicFrequency(), th = theta(x, t);
        // Height above the bottom; between the still level and a crest the
        // profiles are used as they extrapolate (the usual first-order practice).
        const double s = std::max(z - stillWaterLevel + depth, 0.0);
        const double sh = std::sinh(kh);
        u += a*omega0*std::cosh(k*s)/sh*std::cos(th);
        w += a*omega0*std::sinh(k*s)/sh*std::sin(th);
        if (order >= 2)
        {
            const double c2 = 0.75*k*a*a*omega0/(sh*sh*sh*sh);
            u += c2*std::cosh(2*k*s)*std::cos(2*th);
            w += c2*std::sinh(2*k*s)*std::sin(2*th);
        }
    }

    //- Fraction of a vertical face [zMin, zMax] at x below the surface
    double wetFraction(const double x, const double zMin, const double zMax, const double t) const
    {
        const double surface = stillWaterLevel + elevation(x, t);
        if (zMax <= zMin) return surface >= zMax ? 1.0 : 0.0;
        return std::min(std::max((surface - zMin)/(zMax - zMin), 0.0), 1.0);
    }
};

} // namespace seapropWaves

#endif
