// GoogleTest entry: OpenFOAM errors throw, so tests can expect them
#include "error.H"
#include <gtest/gtest.h>

int main(int argc, char** argv)
{
    Foam::FatalError.throwExceptions();
    Foam::FatalIOError.throwExceptions();
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
