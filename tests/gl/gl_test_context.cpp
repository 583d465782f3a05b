#include "gl_test_context.h"

#include <memory>
#include <string>

#include "gl/osmesa_context.h"

namespace fp::test {
namespace {

struct SharedContext {
    std::unique_ptr<OsMesaContext> context;
    GlFunctions gl;
    std::unique_ptr<GpuMarchingTetrahedra> extractor;  // destroyed before the context
    std::string error;
};

SharedContext& shared()
{
    static SharedContext s = [] {
        SharedContext made;
        try {
            made.context = std::make_unique<OsMesaContext>();
            made.gl = GlFunctions::load(OsMesaContext::loader());
        } catch (const std::exception& e) {
            made.context.reset();
            made.error = e.what();
        }
        return made;
    }();
    return s;
}

}  // namespace

void GlTest::SetUp()
{
    SharedContext& s = shared();
    ASSERT_TRUE(s.context) << "no OpenGL 4.3 core context through OSMesa: " << s.error;
    s.context->makeCurrent();
}

const GlFunctions& GlTest::gl() const { return shared().gl; }

GpuMarchingTetrahedra& GlTest::extractor() const
{
    SharedContext& s = shared();
    if (!s.extractor) s.extractor = std::make_unique<GpuMarchingTetrahedra>(s.gl);
    return *s.extractor;
}

}  // namespace fp::test
