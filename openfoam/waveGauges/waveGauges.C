/*---------------------------------------------------------------------------*\
  seaprop: wave gauges for a VOF wave tank (the model and its dictionary:
  waveGauges.H)
\*---------------------------------------------------------------------------*/

#include "waveGauges.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(waveGauges, 0);
    addToRunTimeSelectionTable(functionObject, waveGauges, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::waveGauges::selectColumns()
{
    const pointField& points = mesh_.points();
    const labelListList& cellPoints = mesh_.cellPoints();
    const volVectorField& centres = mesh_.C();
    List<DynamicList<label>> cells(gaugeX_.size());
    List<DynamicList<scalar>> heights(gaugeX_.size());
    List<DynamicList<scalar>> bottoms(gaugeX_.size());

    // By the cell centre, half-open: x_g - C_x in [-h/2, h/2) with h the
    // cell's x extent. (By the cells' bounds, a gauge on a face can fall in
    // both neighbours where blockMesh's interpolated points differ by
    // rounding along the face.)
    forAll(cellPoints, celli)
    {
        boundBox box(points, cellPoints[celli], false);
        const vector& c = centres[celli];
        const scalar halfY = 0.5*(box.max().y() - box.min().y());
        if (gaugeY_ - c.y() < -halfY || gaugeY_ - c.y() >= halfY) continue;
        const scalar halfX = 0.5*(box.max().x() - box.min().x());
        forAll(gaugeX_, i)
        {
            const scalar offset = gaugeX_[i] - c.x();
            if (offset >= -halfX && offset < halfX)
            {
                cells[i].append(celli);
                heights[i].append(box.max().z() - box.min().z());
                bottoms[i].append(box.min().z());
            }
        }
    }

    columnCells_.setSize(gaugeX_.size());
    cellHeights_.setSize(gaugeX_.size());
    cellBottoms_.setSize(gaugeX_.size());
    forAll(gaugeX_, i)
    {
        columnCells_[i].transfer(cells[i]);
        cellHeights_[i].transfer(heights[i]);
        cellBottoms_[i].transfer(bottoms[i]);
        const label count = returnReduce(columnCells_[i].size(), sumOp<label>());
        if (count == 0)
        {
            FatalErrorInFunction
                << "waveGauges " << name() << ": gauge " << i + 1 << " at x = "
                << gaugeX_[i] << ", y = " << gaugeY_ << " m is outside the mesh"
                << exit(FatalError);
        }
        Info<< "waveGauges " << name() << ": gauge " << i + 1 << " x = "
            << gaugeX_[i] << " m, " << count << " cells" << endl;
    }
}


void Foam::functionObjects::waveGauges::createFile()
{
    if (!Pstream::master() || file_.valid()) return;
    const Time& time = mesh_.time();
    const fileName dir =
        time.globalPath()/"postProcessing"/name()/time.timeName(time.startTime().value());
    mkDir(dir);
    file_.reset(new OFstream(dir/"waveGauges.dat"));
    file_() << "# waveGauges " << name() << ": " << alphaName_
        << " integrated over vertical columns at y = " << gaugeY_
        << " m, eta above the still water level z = " << stillWaterLevel_
        << " m; gauge x [m]:";
    forAll(gaugeX_, i) file_() << ' ' << gaugeX_[i];
    file_() << nl << "# time";
    forAll(gaugeX_, i)
    {
        file_() << " eta_" << (i + 1 < 10 ? "0" : "") << i + 1 << "[m]";
    }
    file_() << endl;
    file_().precision(10);
}


Foam::scalar Foam::functionObjects::waveGauges::elevation(const label i) const
{
    const volScalarField& alpha = lookupObject<volScalarField>(alphaName_);
    scalar water = 0;
    scalar bottom = GREAT;
    forAll(columnCells_[i], j)
    {
        water += alpha[columnCells_[i][j]]*cellHeights_[i][j];
        bottom = min(bottom, cellBottoms_[i][j]);
    }
    reduce(water, sumOp<scalar>());
    reduce(bottom, minOp<scalar>());
    return bottom + water - stillWaterLevel_;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::waveGauges::waveGauges
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    alphaName_("alpha.water"),
    stillWaterLevel_(0),
    gaugeY_(0)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::waveGauges::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    alphaName_ = dict.lookupOrDefault<word>("alpha", "alpha.water");
    stillWaterLevel_ = dict.get<scalar>("stillWaterLevel");
    gaugeX_ = dict.get<scalarList>("gaugeX");
    if (gaugeX_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "waveGauges " << name() << ": gaugeX lists no gauge" << exit(FatalIOError);
    }
    gaugeY_ = dict.lookupOrDefault<scalar>("gaugeY", mesh_.bounds().centre().y());
    selectColumns();
    return true;
}


bool Foam::functionObjects::waveGauges::execute()
{
    return true;
}


bool Foam::functionObjects::waveGauges::write()
{
    scalarList eta(gaugeX_.size());
    forAll(gaugeX_, i) eta[i] = elevation(i);
    if (!Pstream::master()) return true;
    createFile();
    file_() << mesh_.time().value();
    forAll(eta, i) file_() << ' ' << eta[i];
    file_() << endl;
    return true;
}


// ************************************************************************* //
