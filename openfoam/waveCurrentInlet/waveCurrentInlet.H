/*---------------------------------------------------------------------------*\
  seaprop: a regular Stokes wave on a uniform current as inlet boundary
  conditions for OpenFOAM (v1912) VOF solvers (in
  libseapropActuatorDiskPropeller.so with the disk)
-------------------------------------------------------------------------------
Classes
    Foam::waveCurrentInletVelocityFvPatchVectorField  (type waveCurrentInletVelocity)
    Foam::waveCurrentInletAlphaFvPatchScalarField     (type waveCurrentInletAlpha)

Description
    v1912's waveModels (StokesI/II/V, irregular) have no current; only the
    streamFunction model has one (uMean, with Fenton coefficients the user
    must supply). A propeller below waves in the ship's frame needs both: the
    stream past the disk at the ship's speed and the head wave at the
    encounter frequency. These two conditions impose, at each inlet face,
    the wave of ../common/seapropStokesWaveCurrent.H (Stokes first or second
    order relative to the water, Dean & Dalrymple 1991):

    - waveCurrentInletAlpha: the face's wet fraction (eta - z_min)/(z_max - z_min),
      clipped to [0, 1], with z_min, z_max the face's vertical extent;
    - waveCurrentInletVelocity: U_c + alpha_f (u', w') with the orbital
      velocity at the middle of the face's wet part, so the air above moves
      with the stream.

    The wave is ramped in over rampTime (amplitude ~ t/rampTime). There is no
    active absorption at the inlet: waves reflected back to it leave only
    through the outlet's sponge.

Usage
    \verbatim
    inlet
    {
        type            waveCurrentInletVelocity;   // or waveCurrentInletAlpha
        waveHeight      0.119;       // H [m]
        waveLength      2.515;       // lambda [m]
        depth           2.012;       // h [m]
        current         0.757;       // U_c along +x [m/s]
        stillWaterLevel 0;           // z of the still water surface [m]
        rampTime        1.8;         // [s]
        order           2;           // 1 or 2, optional (default 2)
        phase           0;           // [rad], optional
        value           uniform (0.757 0 0);
    }
    \endverbatim
    g is read from the case (constant/g).

\*---------------------------------------------------------------------------*/

#ifndef seapropWaveCurrentInlet_H
#define seapropWaveCurrentInlet_H

#include "fixedValueFvPatchFields.H"
#include "seapropStokesWaveCurrent.H"

namespace Foam
{

//- Reads the wave's dictionary entries (and g from the registry)
seapropWaves::StokesWaveCurrent readWaveCurrent(const dictionary& dict, const objectRegistry& db);

//- Writes them back
void writeWaveCurrent(const seapropWaves::StokesWaveCurrent& wave, Ostream& os);

//- Per patch face: centre x and vertical extent
void faceVerticalExtents(const fvPatch& patch, scalarField& x, scalarField& zMin, scalarField& zMax);


class waveCurrentInletVelocityFvPatchVectorField
:
    public fixedValueFvPatchVectorField
{
    seapropWaves::StokesWaveCurrent wave_;

public:

    TypeName("waveCurrentInletVelocity");

    waveCurrentInletVelocityFvPatchVectorField
    (
        const fvPatch&,
        const DimensionedField<vector, volMesh>&
    );

    waveCurrentInletVelocityFvPatchVectorField
    (
        const fvPatch&,
        const DimensionedField<vector, volMesh>&,
        const dictionary&
    );

    waveCurrentInletVelocityFvPatchVectorField
    (
        const waveCurrentInletVelocityFvPatchVectorField&,
        const fvPatch&,
        const DimensionedField<vector, volMesh>&,
        const fvPatchFieldMapper&
    );

    waveCurrentInletVelocityFvPatchVectorField
    (
        const waveCurrentInletVelocityFvPatchVectorField&
    );

    waveCurrentInletVelocityFvPatchVectorField
    (
        const waveCurrentInletVelocityFvPatchVectorField&,
        const DimensionedField<vector, volMesh>&
    );

    virtual tmp<fvPatchVectorField> clone() const
    {
        return tmp<fvPatchVectorField>(new waveCurrentInletVelocityFvPatchVectorField(*this));
    }

    virtual tmp<fvPatchVectorField> clone(const DimensionedField<vector, volMesh>& iF) const
    {
        return tmp<fvPatchVectorField>(new waveCurrentInletVelocityFvPatchVectorField(*this, iF));
    }

    virtual void updateCoeffs();

    virtual void write(Ostream&) const;
};


class waveCurrentInletAlphaFvPatchScalarField
:
    public fixedValueFvPatchScalarField
{
    seapropWaves::StokesWaveCurrent wave_;

public:

    TypeName("waveCurrentInletAlpha");

    waveCurrentInletAlphaFvPatchScalarField
    (
        const fvPatch&,
        const DimensionedField<scalar, volMesh>&
    );

    waveCurrentInletAlphaFvPatchScalarField
    (
        const fvPatch&,
        const DimensionedField<scalar, volMesh>&,
        const dictionary&
    );

    waveCurrentInletAlphaFvPatchScalarField
    (
        const waveCurrentInletAlphaFvPatchScalarField&,
        const fvPatch&,
        const DimensionedField<scalar, volMesh>&,
        const fvPatchFieldMapper&
    );

    waveCurrentInletAlphaFvPatchScalarField
    (
        const waveCurrentInletAlphaFvPatchScalarField&
    );

    waveCurrentInletAlphaFvPatchScalarField
    (
        const waveCurrentInletAlphaFvPatchScalarField&,
        const DimensionedField<scalar, volMesh>&
    );

    virtual tmp<fvPatchScalarField> clone() const
    {
        return tmp<fvPatchScalarField>(new waveCurrentInletAlphaFvPatchScalarField(*this));
    }

    virtual tmp<fvPatchScalarField> clone(const DimensionedField<scalar, volMesh>& iF) const
    {
        return tmp<fvPatchScalarField>(new waveCurrentInletAlphaFvPatchScalarField(*this, iF));
    }

    virtual void updateCoeffs();

    virtual void write(Ostream&) const;
};

} // End namespace Foam

#endif
