/*---------------------------------------------------------------------------*\
  seaprop: a regular Stokes wave on a uniform current as inlet boundary
  conditions (the model and its dictionary: waveCurrentInlet.H)
\*---------------------------------------------------------------------------*/

#include "waveCurrentInlet.H"
#include "addToRunTimeSelectionTable.H"
#include "uniformDimensionedFields.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * Shared helpers  * * * * * * * * * * * * * * //

seapropWaves::StokesWaveCurrent Foam::readWaveCurrent(const dictionary& dict, const objectRegistry& db)
{
    seapropWaves::StokesWaveCurrent wave;
    wave.height = dict.get<scalar>("waveHeight");
    wave.wavelength = dict.get<scalar>("waveLength");
    wave.depth = dict.get<scalar>("depth");
    wave.current = dict.get<scalar>("current");
    wave.stillWaterLevel = dict.get<scalar>("stillWaterLevel");
    wave.rampTime = dict.lookupOrDefault<scalar>("rampTime", 0);
    wave.order = dict.lookupOrDefault<label>("order", 2);
    wave.phase = dict.lookupOrDefault<scalar>("phase", 0);
    if (wave.height <= 0 || wave.wavelength <= 0 || wave.depth <= 0 || (wave.order != 1 && wave.order != 2))
    {
        FatalIOErrorInFunction(dict)
            << "waveCurrentInlet: waveHeight, waveLength and depth must be positive and order 1 or 2"
            << exit(FatalIOError);
    }
    if (db.foundObject<uniformDimensionedVectorField>("g"))
    {
        wave.gravity = mag(db.lookupObject<uniformDimensionedVectorField>("g").value());
    }
    return wave;
}


void Foam::writeWaveCurrent(const seapropWaves::StokesWaveCurrent& wave, Ostream& os)
{
    os.writeEntry("waveHeight", wave.height);
    os.writeEntry("waveLength", wave.wavelength);
    os.writeEntry("depth", wave.depth);
    os.writeEntry("current", wave.current);
    os.writeEntry("stillWaterLevel", wave.stillWaterLevel);
    os.writeEntry("rampTime", wave.rampTime);
    os.writeEntry("order", label(wave.order));
    os.writeEntry("phase", wave.phase);
}


void Foam::faceVerticalExtents(const fvPatch& patch, scalarField& x, scalarField& zMin, scalarField& zMax)
{
    const polyPatch& pp = patch.patch();
    const pointField& points = pp.localPoints();
    const faceList& faces = pp.localFaces();
    x = patch.Cf().component(vector::X);
    zMin.setSize(faces.size());
    zMax.setSize(faces.size());
    forAll(faces, facei)
    {
        zMin[facei] = GREAT;
        zMax[facei] = -GREAT;
        forAll(faces[facei], i)
        {
            zMin[facei] = min(zMin[facei], points[faces[facei][i]].z());
            zMax[facei] = max(zMax[facei], points[faces[facei][i]].z());
        }
    }
}


// * * * * * * * * * * * * * * * * Velocity  * * * * * * * * * * * * * * * * //

Foam::waveCurrentInletVelocityFvPatchVectorField::waveCurrentInletVelocityFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    fixedValueFvPatchVectorField(p, iF)
{}


Foam::waveCurrentInletVelocityFvPatchVectorField::waveCurrentInletVelocityFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    fixedValueFvPatchVectorField(p, iF, dict, false),
    wave_(readWaveCurrent(dict, iF.db()))
{
    if (dict.found("value"))
    {
        fvPatchVectorField::operator=(vectorField("value", dict, p.size()));
    }
    else
    {
        fvPatchVectorField::operator=(vector(wave_.current, 0, 0));
    }
}


Foam::waveCurrentInletVelocityFvPatchVectorField::waveCurrentInletVelocityFvPatchVectorField
(
    const waveCurrentInletVelocityFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    fixedValueFvPatchVectorField(ptf, p, iF, mapper),
    wave_(ptf.wave_)
{}


Foam::waveCurrentInletVelocityFvPatchVectorField::waveCurrentInletVelocityFvPatchVectorField
(
    const waveCurrentInletVelocityFvPatchVectorField& ptf
)
:
    fixedValueFvPatchVectorField(ptf),
    wave_(ptf.wave_)
{}


Foam::waveCurrentInletVelocityFvPatchVectorField::waveCurrentInletVelocityFvPatchVectorField
(
    const waveCurrentInletVelocityFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    fixedValueFvPatchVectorField(ptf, iF),
    wave_(ptf.wave_)
{}


void Foam::waveCurrentInletVelocityFvPatchVectorField::updateCoeffs()
{
    if (updated()) return;
    const scalar t = db().time().value();
    scalarField x, zMin, zMax;
    faceVerticalExtents(patch(), x, zMin, zMax);
    vectorField& U = *this;
    forAll(U, facei)
    {
        const scalar wet = wave_.wetFraction(x[facei], zMin[facei], zMax[facei], t);
        const scalar surface = wave_.stillWaterLevel + wave_.elevation(x[facei], t);
        const scalar zWet = 0.5*(zMin[facei] + min(zMax[facei], surface));
        double u = wave_.current, w = 0;
        if (wet > 0) wave_.velocity(x[facei], zWet, t, u, w);
        U[facei] = vector(wave_.current + wet*(u - wave_.current), 0, wet*w);
    }
    fixedValueFvPatchVectorField::updateCoeffs();
}


void Foam::waveCurrentInletVelocityFvPatchVectorField::write(Ostream& os) const
{
    fvPatchVectorField::write(os);
    writeWaveCurrent(wave_, os);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * Alpha * * * * * * * * * * * * * * * * * //

Foam::waveCurrentInletAlphaFvPatchScalarField::waveCurrentInletAlphaFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF
)
:
    fixedValueFvPatchScalarField(p, iF)
{}


Foam::waveCurrentInletAlphaFvPatchScalarField::waveCurrentInletAlphaFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const dictionary& dict
)
:
    fixedValueFvPatchScalarField(p, iF, dict, false),
    wave_(readWaveCurrent(dict, iF.db()))
{
    if (dict.found("value"))
    {
        fvPatchScalarField::operator=(scalarField("value", dict, p.size()));
    }
    else
    {
        fvPatchScalarField::operator=(0);
    }
}


Foam::waveCurrentInletAlphaFvPatchScalarField::waveCurrentInletAlphaFvPatchScalarField
(
    const waveCurrentInletAlphaFvPatchScalarField& ptf,
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    fixedValueFvPatchScalarField(ptf, p, iF, mapper),
    wave_(ptf.wave_)
{}


Foam::waveCurrentInletAlphaFvPatchScalarField::waveCurrentInletAlphaFvPatchScalarField
(
    const waveCurrentInletAlphaFvPatchScalarField& ptf
)
:
    fixedValueFvPatchScalarField(ptf),
    wave_(ptf.wave_)
{}


Foam::waveCurrentInletAlphaFvPatchScalarField::waveCurrentInletAlphaFvPatchScalarField
(
    const waveCurrentInletAlphaFvPatchScalarField& ptf,
    const DimensionedField<scalar, volMesh>& iF
)
:
    fixedValueFvPatchScalarField(ptf, iF),
    wave_(ptf.wave_)
{}


void Foam::waveCurrentInletAlphaFvPatchScalarField::updateCoeffs()
{
    if (updated()) return;
    const scalar t = db().time().value();
    scalarField x, zMin, zMax;
    faceVerticalExtents(patch(), x, zMin, zMax);
    scalarField& alpha = *this;
    forAll(alpha, facei)
    {
        alpha[facei] = wave_.wetFraction(x[facei], zMin[facei], zMax[facei], t);
    }
    fixedValueFvPatchScalarField::updateCoeffs();
}


void Foam::waveCurrentInletAlphaFvPatchScalarField::write(Ostream& os) const
{
    fvPatchScalarField::write(os);
    writeWaveCurrent(wave_, os);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * Registration  * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField(fvPatchVectorField, waveCurrentInletVelocityFvPatchVectorField);
    makePatchTypeField(fvPatchScalarField, waveCurrentInletAlphaFvPatchScalarField);
}

// ************************************************************************* //
