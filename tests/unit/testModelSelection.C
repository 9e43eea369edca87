// Run-time selection: unknown names fail with the valid ones listed
#include "sphKernel.H"
#include "equationOfState.H"
#include "densityReinitialisation.H"
#include "sphSystem.H"
#include "surfaceTension.H"
#include "viscosityModel.H"
#include "testHelpers.H"
#include <gtest/gtest.h>

using namespace Foam;

using sphTest::ioErrorOf;


TEST(modelSelection, unknownKernelListsValidKernels)
{
    const std::string msg = ioErrorOf([]
    {
        sphKernel::New(sphTest::dictFromString("kernel quintic; hByDx 1.3;"), 1e-6);
    });
    EXPECT_NE(msg.find("quintic"), std::string::npos) << msg;
    EXPECT_NE(msg.find("cubicBSpline"), std::string::npos) << msg;
    EXPECT_NE(msg.find("wendlandC2"), std::string::npos) << msg;
}


TEST(modelSelection, unknownEquationOfStateListsValidModels)
{
    const std::string msg = ioErrorOf([]
    {
        equationOfState::New(sphTest::dictFromString("model stiffGas; rho0 1000;"));
    });
    EXPECT_NE(msg.find("stiffGas"), std::string::npos) << msg;
    EXPECT_NE(msg.find("MieGruneisen"), std::string::npos) << msg;
    EXPECT_NE(msg.find("Tait"), std::string::npos) << msg;
}


TEST(modelSelection, unknownReinitialisationListsValidModels)
{
    const std::string msg = ioErrorOf([]
    {
        densityReinitialisation::New(sphTest::dictFromString("model kriging;"));
    });
    EXPECT_NE(msg.find("kriging"), std::string::npos) << msg;
    EXPECT_NE(msg.find("MLS"), std::string::npos) << msg;
    EXPECT_NE(msg.find("shepard"), std::string::npos) << msg;
}


TEST(modelSelection, unknownDensityTreatmentListsValidOnes)
{
    const std::string msg = ioErrorOf([]
    {
        std::string text(sphTest::sphPropertiesText("continuity"));
        text.replace(text.find("continuity"), 10, "lagrangianDensity");
        sphSystem sph
        (
            sphTest::dictFromString(text),
            sphParticles(),
            1e-6,
            boundBox(vector::uniform(-1), vector::uniform(1))
        );
    });
    EXPECT_NE(msg.find("lagrangianDensity"), std::string::npos) << msg;
    EXPECT_NE(msg.find("numberDensity"), std::string::npos) << msg;
}


TEST(modelSelection, missingAndMisspeltEntriesAreNamed)
{
    // Missing coefficient
    std::string msg = ioErrorOf([]
    {
        equationOfState::New
        (
            sphTest::dictFromString("model Tait; rho0 1000; gamma 7;")
        );
    });
    EXPECT_NE(msg.find("Entry 'c0' not found"), std::string::npos) << msg;

    // Misspelt optional entry
    msg = ioErrorOf([]
    {
        densityReinitialisation::New
        (
            sphTest::dictFromString("model MLS; intervall 10;")
        );
    });
    EXPECT_NE(msg.find("Unknown entry 'intervall'"), std::string::npos) << msg;

    // Out of range
    msg = ioErrorOf([]
    {
        equationOfState::New
        (
            sphTest::dictFromString("model Tait; rho0 -1; c0 10; gamma 7;")
        );
    });
    EXPECT_NE(msg.find("'rho0'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("positive"), std::string::npos) << msg;
}


TEST(modelSelection, surfaceTensionModels)
{
    // Absent: none, sigma 0
    autoPtr<surfaceTension> st(surfaceTension::New(dictionary()));
    EXPECT_EQ(st->sigma(), 0);
    EXPECT_EQ(st->type(), "none");

    st = surfaceTension::New
    (
        sphTest::dictFromString("surfaceTension { model csf; sigma 0.0728; }")
    );
    EXPECT_EQ(st->type(), "csf");
    EXPECT_EQ(st->sigma(), 0.0728);

    std::string msg = ioErrorOf([]
    {
        surfaceTension::New
        (
            sphTest::dictFromString("surfaceTension { model magic; sigma 1; }")
        );
    });
    EXPECT_NE(msg.find("magic"), std::string::npos) << msg;
    EXPECT_NE(msg.find("csf"), std::string::npos) << msg;

    msg = ioErrorOf([]
    {
        surfaceTension::New
        (
            sphTest::dictFromString("surfaceTension { model csf; sigma -1; }")
        );
    });
    EXPECT_NE(msg.find("'sigma'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("must be"), std::string::npos) << msg;
}


TEST(modelSelection, viscosityModels)
{
    using sphTest::dictFromString;

    // The paper's cases: artificialViscosity alone is the artificial model
    autoPtr<viscosityModel> v
    (
        viscosityModel::New
        (
            dictFromString("artificialViscosity { alpha 0.1; beta 0.2; }")
        )
    );
    EXPECT_EQ(v->alpha(), 0.1);
    EXPECT_EQ(v->beta(), 0.2);
    EXPECT_EQ(v->mu(), 0);

    v = viscosityModel::New
    (
        dictFromString("viscosity { model artificial; alpha 0.05; }")
    );
    EXPECT_EQ(v->type(), "artificial");
    EXPECT_EQ(v->alpha(), 0.05);
    EXPECT_EQ(v->beta(), 0);

    // morris: water by default, with an optional stabilising term
    v = viscosityModel::New
    (
        dictFromString
        (
            "viscosity { model morris; } artificialViscosity { alpha 0.02; }"
        )
    );
    EXPECT_EQ(v->type(), "morris");
    EXPECT_EQ(v->mu(), 1.0e-3);
    EXPECT_EQ(v->alpha(), 0.02);
    EXPECT_NEAR(v->effectiveMu(1000, 20, 1e-6), 1e-3 + 1000*0.02*20*1e-6/10, 1e-15);

    // monaghanCleary: the same mu, in the other pair form
    v = viscosityModel::New
    (
        dictFromString("viscosity { model monaghanCleary; mu 2e-3; }")
    );
    EXPECT_EQ(v->type(), "monaghanCleary");
    EXPECT_EQ(v->mu(), 2e-3);
    EXPECT_EQ(v->monaghanClearyMu(), 2e-3);
    EXPECT_EQ(v->morrisMu(), 0);

    v = viscosityModel::New(dictFromString("viscosity { model none; }"));
    EXPECT_EQ(v->alpha(), 0);
    EXPECT_EQ(v->mu(), 0);

    const std::string unknown = ioErrorOf([]
    {
        viscosityModel::New(dictFromString("viscosity { model sutherland; }"));
    });
    EXPECT_NE(unknown.find("sutherland"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("morris"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("artificial"), std::string::npos) << unknown;

    const std::string twice = ioErrorOf([]
    {
        viscosityModel::New
        (
            dictFromString
            (
                "viscosity { model artificial; alpha 0.1; }"
                " artificialViscosity { alpha 0.1; }"
            )
        );
    });
    EXPECT_NE(twice.find("one place"), std::string::npos) << twice;

    const std::string negative = ioErrorOf([]
    {
        viscosityModel::New
        (
            dictFromString("viscosity { model morris; mu -1; }")
        );
    });
    EXPECT_NE(negative.find("'mu'"), std::string::npos) << negative;
    EXPECT_NE(negative.find("positive"), std::string::npos) << negative;

    const std::string misspelt = ioErrorOf([]
    {
        viscosityModel::New
        (
            dictFromString("viscosity { model morris; nu 1e-6; }")
        );
    });
    EXPECT_NE(misspelt.find("Unknown entry 'nu'"), std::string::npos)
        << misspelt;
    EXPECT_NE(misspelt.find("mu"), std::string::npos) << misspelt;
}
