// The binary encoding of a scene (RISpec 3.2 Appendix C, written by the test's
// own encoder) renders the image its ASCII encoding renders, bit for bit; so
// does its gzip-compressed form.
#include <gtest/gtest.h>
#include <zlib.h>

#include "core/render/render_rib.h"
#include "core/rib/binary_rib_test_util.h"

namespace reyes {
namespace {

// Every number is exact in binary fixed point or 32-bit float, so both
// encodings carry the same values.
test::BinaryRibWriter scene() {
  test::BinaryRibWriter w;
  w.request("Format").number(64).number(48).number(1);
  w.request("PixelSamples").number(2).number(2);
  w.request("Projection").string("perspective").string("fov").floats({40});
  w.request("Translate").number(0).number(0).number(5);
  w.request("WorldBegin");
  w.request("LightSource").string("distantlight").number(1).string("from").floats({-1, 1, -1});
  w.request("LightSource").string("ambientlight").number(2).string("intensity").floats({0.125});
  w.request("AttributeBegin");
  w.request("Color").floats({1, 0.5, 0.25});
  w.request("Surface").string("plastic").string("Kd").number(0.75).string("roughness").number(0.0625);
  w.request("Translate").number(-0.75).number(0.25).number(0);
  w.request("Sphere").number(1).number(-1).number(1).number(360);
  w.request("AttributeEnd");
  w.request("AttributeBegin");
  w.request("Surface").string("matte");
  w.request("Rotate").number(-30.5).number(1).number(0.5).number(0);
  w.request("Patch").string("bilinear").string("P").floats({0, -1, 0, 2, -1, 0, 0, 1, 1, 2, 1, 1});
  w.request("AttributeEnd");
  w.request("Polygon")
      .string("P")
      .floats({-2, -1.5, 1, 2, -1.5, 1, 2, -1.25, -1})
      .string("Cs")
      .floats({0, 1, 0, 0, 0, 1, 1, 1, 1});
  w.request("WorldEnd");
  return w;
}

FilmImage render(const std::string& rib) {
  DiagnosticSink sink;
  RibRenderResult r = renderRibText(rib, sink);
  EXPECT_TRUE(r.readable);
  EXPECT_EQ(sink.errorCount(), 0);
  EXPECT_EQ(sink.warningCount(), 0);
  EXPECT_EQ(r.frames.size(), 1u);
  return r.frames.empty() ? FilmImage{} : r.frames[0].image;
}

std::string gzipped(const std::string& text) {
  uLongf size = compressBound(uLong(text.size())) + 64;
  std::string out(size, '\0');
  z_stream z{};
  deflateInit2(&z, 6, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY);
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = uInt(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

TEST(BinaryRibImage, BinaryAndAsciiEncodingsRenderTheSameImage) {
  const test::BinaryRibWriter w = scene();
  ASSERT_NE(w.ascii(), w.binary());
  const FilmImage ascii = render(w.ascii());
  const FilmImage binary = render(w.binary());
  ASSERT_FALSE(ascii.rgba.empty());
  EXPECT_EQ(binary.rgba, ascii.rgba);
  // Something is in the picture: not two black images.
  double sum = 0;
  for (float v : ascii.rgba) sum += v;
  EXPECT_GT(sum, 100.0);
}

TEST(BinaryRibImage, GzippedBinaryRendersTheSameImage) {
  const test::BinaryRibWriter w = scene();
  EXPECT_EQ(render(gzipped(w.binary())).rgba, render(w.ascii()).rgba);
}

}  // namespace
}  // namespace reyes
