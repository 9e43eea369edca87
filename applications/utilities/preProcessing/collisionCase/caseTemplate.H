/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Namespace
    Foam::caseTemplate

Description
    Edit the dictionaries of a template case entry by entry, as foamDictionary
    does: a template is read with its FoamFile header, its #directives and
    its $variables kept as they are, an entry is replaced by its scoped name
    (a/b/c), and the result is written back as an OpenFOAM dictionary.
    Setting an entry that the template lacks is an error, so that the code
    and the templates cannot drift apart unnoticed.

SourceFiles
    caseTemplate.C

\*---------------------------------------------------------------------------*/

#ifndef caseTemplate_H
#define caseTemplate_H

#include "dictionary.H"
#include "token.H"
#include "vector.H"
#include "List.H"

namespace Foam
{
namespace caseTemplate
{

//- Read a template dictionary (header, directives and variables kept)
dictionary read(const fileName& file);

//- Replace the entry of a scoped name (sub-dictionaries by '/')
void set(dictionary& dict, const word& scopedName, const UList<token>& value);

//- Tokens of a number (-0 written as 0)
List<token> tokens(const scalar x);

//- Tokens of a label
List<token> tokens(const label n);

//- Tokens of a vector, (x y z)
List<token> tokens(const vector& v);

//- Tokens of a list of vectors, ((x y z) ...)
List<token> tokens(const UList<vector>& list);

//- Tokens of three labels, (i j k)
List<token> tokens(const label i, const label j, const label k);

//- Write a dictionary with its header, noting the dictionary it came from
void write
(
    const fileName& file,
    const dictionary& dict,
    const fileName& source
);

//- Copy a template file unchanged (keeping its permissions)
void copy(const fileName& src, const fileName& dst);

} // End namespace caseTemplate
} // End namespace Foam

#endif
