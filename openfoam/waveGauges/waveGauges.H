/*---------------------------------------------------------------------------*\
  seaprop: wave gauges for a VOF wave tank as an OpenFOAM (v1912) function
  object (in libseapropActuatorDiskPropeller.so with the disk)
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::waveGauges

Group
    grpFieldFunctionObjects

Description
    Free-surface elevation at a list of vertical gauges, every time step,
    in one file: one row per step with every gauge, so a reader tails a
    single file (v1912 has no interfaceHeight function object; a
    volFieldValue per gauge cellZone would need topoSet and one file per
    gauge).

    A gauge at (x_g, y_g) is the column of cells whose centre C is within
    half the cell's extent of it in x and in y, half-open
    (x_g - C_x in [-h_x/2, h_x/2)), so that a gauge on a face belongs to one
    column. seaprop's case writer puts its gauges at column centres. Its elevation above the still
    water level z_0 is the vertical integral of the volume fraction
    (a capacitance gauge's reading):
        \f[
            \eta = z_{bottom} + \sum_i \alpha_i \Delta z_i - z_0
        \f]
    with Delta z_i the z extent of cell i and z_bottom the lowest point of
    the column. Exact for a column of hexahedra stacked in z (blockMesh),
    whatever their grading; with several interfaces above one another it
    gives their mean, as any integral gauge does. Parallel: the sums are
    reduced over the processors, so a column split between them is whole.

    Output: postProcessing/<name>/<startTime>/waveGauges.dat, written by the
    master, columns "# time eta_01[m] eta_02[m] ...".

Usage
    \verbatim
    waveGauges
    {
        type            waveGauges;
        libs            ("libseapropActuatorDiskPropeller.so");
        alpha           alpha.water;      // optional, default alpha.water
        stillWaterLevel 2.0;              // z_0 [m]
        gaugeX          (0.3144 0.6288);  // x_g [m]
        gaugeY          0.005;            // y_g [m], optional: mesh centre
    }
    \endverbatim

SourceFiles
    waveGauges.C

\*---------------------------------------------------------------------------*/

#ifndef seapropWaveGauges_H
#define seapropWaveGauges_H

#include "fvMeshFunctionObject.H"
#include "OFstream.H"
#include "labelList.H"
#include "scalarList.H"

namespace Foam
{
namespace functionObjects
{

class waveGauges
:
    public fvMeshFunctionObject
{
    // Private data

        word alphaName_;
        scalar stillWaterLevel_;
        scalarList gaugeX_;
        scalar gaugeY_;

        //- Per gauge: this processor's cells of its column
        List<labelList> columnCells_;

        //- Per cell of columnCells_: its z extent and lowest z
        List<scalarList> cellHeights_;
        List<scalarList> cellBottoms_;

        autoPtr<OFstream> file_;


    // Private Member Functions

        //- Selects every gauge's column cells
        void selectColumns();

        //- Opens the output file and writes its header (master)
        void createFile();

        //- The elevation of gauge i, reduced over the processors
        scalar elevation(const label i) const;


public:

    //- Runtime type information
    TypeName("waveGauges");


    // Constructors

        waveGauges
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );

        waveGauges(const waveGauges&) = delete;
        void operator=(const waveGauges&) = delete;


    //- Destructor
    virtual ~waveGauges() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        virtual bool execute();

        virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
