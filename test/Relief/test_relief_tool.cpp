// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The `relief` command-line tool: outputs, exit codes, error paths.

#include <gtest/gtest.h>

#include <unistd.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Outcome
{
  int code;
  std::string err;
};

class Tool : public testing::Test
{
protected:
  fs::path dir;

  void SetUp() override
  {
    dir = fs::temp_directory_path() / ("relief_tool_test_" + std::to_string(::getpid()) + "_" +
                                       testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  std::string p(const std::string& name) const { return (dir / name).string(); }

  Outcome run(const std::string& args) const
  {
    const std::string err_file = p("stderr.txt");
    const std::string cmd = std::string(RELIEF_TOOL) + " " + args + " > " + p("stdout.txt") + " 2> " + err_file;
    const int status = std::system(cmd.c_str());
    Outcome r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(err_file)};
    return r;
  }

  static std::string slurp(const std::string& path)
  {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }

  /// The points and faces of an OFF file without colours or normals; a face's
  /// first entry is its corner count, as in the file.
  struct Off_contents
  {
    std::vector<std::array<double, 3> > points;
    std::vector<std::vector<std::size_t> > faces;
  };
  static Off_contents read_off(const std::string& path)
  {
    std::ifstream in(path);
    std::string magic;
    std::size_t nv = 0, nf = 0, ne = 0;
    in >> magic >> nv >> nf >> ne;
    EXPECT_EQ(magic, "OFF") << path;
    Off_contents off;
    off.points.resize(nv);
    for(auto& q : off.points)
      in >> q[0] >> q[1] >> q[2];
    off.faces.resize(nf);
    for(auto& f : off.faces)
    {
      std::size_t k = 0;
      in >> k;
      f.resize(k + 1, 0);
      f[0] = k;
      for(std::size_t i = 1; i <= k; ++i)
        in >> f[i];
    }
    EXPECT_FALSE(in.fail()) << path << " is shorter than its header says";
    return off;
  }

  static std::vector<std::string> lines(const std::string& path)
  {
    std::vector<std::string> v;
    std::ifstream in(path);
    for(std::string l; std::getline(in, l);)
      v.push_back(l);
    return v;
  }

  std::string generate(const std::string& args, const std::string& name)
  {
    const std::string cmd = std::string(RELIEF_GENERATE) + " " + args + " --resolution 50 -o " + p(name) +
                            " --truth-labels " + p(name + ".truth") + " > /dev/null";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
    return p(name);
  }
};

} // namespace

TEST_F(Tool, ExtractWritesEveryOutputInInputOrder)
{
  const std::string in = generate("--base sphere --shape disc", "in.off");
  const std::string before = slurp(in);
  const Outcome r = run("extract " + in + " -o " + p("out.ply") + " --base " + p("base.off") + " --heights " +
                    p("h.txt") + " --labels " + p("l.txt") + " --relief-mesh " + p("r.off") + " --report " +
                    p("rep.json") + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err; // --quiet
  EXPECT_EQ(slurp(in), before);        // the input is never written

  const auto labels = lines(p("l.txt"));
  const auto heights = lines(p("h.txt"));
  const auto truth = lines(in + ".truth");
  ASSERT_EQ(labels.size(), 2500u);
  ASSERT_EQ(heights.size(), 2500u);
  std::size_t relief = 0, agree = 0, counted = 0;
  double lowest_relief = 1e300, highest_background = -1e300;
  for(std::size_t i = 0; i < labels.size(); ++i)
  {
    ASSERT_TRUE(labels[i] == "0" || labels[i] == "1");
    relief += labels[i] == "1";
    if(truth[i] != "-1")
    {
      ++counted;
      agree += (labels[i] == "1") == (truth[i] == "1");
    }
    const double h = std::stod(heights[i]);
    if(labels[i] == "1")
      lowest_relief = std::min(lowest_relief, h);
    else
      highest_background = std::max(highest_background, h);
  }
  EXPECT_GT(relief, 0u);
  EXPECT_GE(double(agree), 0.97 * double(counted));
  // the labels are one threshold on the written heights
  EXPECT_GT(lowest_relief, 0.);
  EXPECT_GT(lowest_relief, highest_background);

  const Off_contents base = read_off(p("base.off"));
  EXPECT_EQ(base.points.size(), 2500u);
  EXPECT_EQ(base.faces.size(), read_off(in).faces.size());
  EXPECT_EQ(read_off(p("r.off")).points.size(), relief);

  const std::string ply = slurp(p("out.ply"));
  EXPECT_NE(ply.find("property double height"), std::string::npos);
  EXPECT_NE(ply.find("property uchar label"), std::string::npos);
  EXPECT_NE(ply.find("property uchar red"), std::string::npos);

  const std::string report = slurp(p("rep.json"));
  EXPECT_NE(report.find("\"vertices\": 2500"), std::string::npos) << report;
  EXPECT_NE(report.find("\"relief_vertices\": " + std::to_string(relief)), std::string::npos) << report;
  EXPECT_NE(report.find("\"orientation\": \"raised\""), std::string::npos);
  EXPECT_NE(report.find("\"refine\""), std::string::npos);
}

TEST_F(Tool, DetectsALoweredRelief)
{
  const std::string in = generate("--shape ring --lowered", "engraved.off");
  const Outcome r = run("extract " + in + " --report " + p("rep.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurp(p("rep.json")).find("\"orientation\": \"lowered\""), std::string::npos);
}

TEST_F(Tool, UserThreshold)
{
  const std::string in = generate("--shape domes", "domes.off");
  ASSERT_EQ(run("extract " + in + " --labels " + p("auto.txt")).code, 0);
  ASSERT_EQ(run("extract " + in + " --threshold 0.04 --labels " + p("high.txt") + " --report " + p("r.json")).code, 0);
  std::size_t a = 0, h = 0;
  for(const auto& l : lines(p("auto.txt")))
    a += l == "1";
  for(const auto& l : lines(p("high.txt")))
    h += l == "1";
  EXPECT_GT(h, 0u);
  EXPECT_LT(h, a);
  EXPECT_NE(slurp(p("r.json")).find("\"threshold_from_user\": true"), std::string::npos);
}

TEST_F(Tool, GivenScalesAreUsedAndReported)
{
  const std::string in = generate("--shape disc --texture 0.15 --random-texture", "textured.off");
  auto reported = [&](const std::string& report, const std::string& key) {
    const std::string text = slurp(report), field = "\"" + key + "\": ";
    const std::size_t at = text.find(field);
    return at == std::string::npos ? -1. : std::atof(text.c_str() + at + field.size());
  };
  ASSERT_EQ(run("extract " + in + " --report " + p("auto.json")).code, 0);
  EXPECT_GT(reported(p("auto.json"), "detail_scale"), 0.); // the texture is found without an option
  Outcome r = run("extract " + in + " --detail-scale 0 --smoothing-scale 0.9 --report " + p("given.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(reported(p("given.json"), "detail_scale"), 0.);
  EXPECT_EQ(reported(p("given.json"), "smoothing_scale"), 0.9);
  // a detail as wide as the smoothing scale: refused by the extraction, nothing written
  r = run("extract " + in + " --detail-scale 0.9 --smoothing-scale 0.9 --labels " + p("l.txt"));
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("must be smaller than the smoothing scale"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(p("l.txt")));
  for(const std::string bad : {"--smoothing-scale 0", "--smoothing-scale -1", "--smoothing-scale abc",
                               "--detail-scale -0.1", "--detail-scale inf", "--detail-scale"})
  {
    r = run("extract " + in + " " + bad + " --labels " + p("l.txt"));
    EXPECT_EQ(r.code, 1) << bad;
    EXPECT_NE(r.err.find(bad.substr(0, bad.find(' '))), std::string::npos) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(p("l.txt"))) << bad;
  }
}

TEST_F(Tool, HelpAndUsageErrors)
{
  EXPECT_EQ(run("--help").code, 0);
  EXPECT_EQ(run("extract --help").code, 0);
  EXPECT_NE(slurp(p("stdout.txt")).find("--relief-mesh"), std::string::npos);
  EXPECT_EQ(run("").code, 1);
  EXPECT_EQ(run("frobnicate").code, 1);
  EXPECT_EQ(run("extract").code, 1);
  const std::string in = generate("", "a.off");
  Outcome r = run("extract " + in + " --no-such-option");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--no-such-option"), std::string::npos);
  EXPECT_EQ(run("extract " + in + " --threshold -1").code, 1);
  EXPECT_EQ(run("extract " + in + " --threshold abc").code, 1);
  EXPECT_EQ(run("extract " + in + " --orientation sideways").code, 1);
  EXPECT_EQ(run("extract " + in + " -o " + p("out.off")).code, 1); // -o writes PLY
  // the input as an output, and an output in a missing folder
  const std::string before = slurp(in);
  EXPECT_EQ(run("extract " + in + " --labels " + in).code, 1);
  EXPECT_EQ(slurp(in), before);
  r = run("extract " + in + " --labels " + p("missing/dir/l.txt"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos);
}

TEST_F(Tool, BadInputsExitWithCode2AndNoOutput)
{
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(p(name), std::ios::binary) << text;
    return p(name);
  };
  const std::vector<std::string> bad = {
    p("missing.off"),
    write("empty.off", ""),
    write("garbage.off", std::string("\x01\x02\x03garbage\xff", 12)),
    write("truncated.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n"),
    write("index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
    write("nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"),
    write("nofaces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"),
    write("wrong.xyz", "0 0 0\n"),
    write("coincident.off", "OFF\n4 2 0\n1 1 1\n1 1 1\n1 1 1\n1 1 1\n3 0 1 2\n3 0 2 3\n"),
    write("zero_area.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n3 0 1 2\n3 1 3 2\n"),
    write("inf.off", "OFF\n3 1 0\n0 0 0\ninf 0 0\n0 1 0\n3 0 1 2\n"),
    write("nonmanifold.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n"),
    write("truncated.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n"),
    write("truncated.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n"),
    write("truncated.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"),
    write("int_coords.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty uint32 x\nproperty float y\n"
                            "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                            "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
    write("huge.ply", "ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\n"
                      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n"),
    write("huge.stl", std::string(80, ' ') + std::string("\xff\xff\xff\x7f", 4)), // binary, 2^31 facets declared
    write("huge.off", "OFF\n1000000000 1000000000 0\n0 0 0\n1 0 0\n"),
  };
  for(const std::string& in : bad)
  {
    const Outcome r = run("extract " + in + " --labels " + p("l.txt"));
    EXPECT_EQ(r.code, 2) << in << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err; // one line
    EXPECT_FALSE(fs::exists(p("l.txt"))) << in;
  }
}

// CGAL 5.5.1's OFF and PLY readers convert these values unchecked (undefined
// behaviour there, or an allocation of gigabytes; found by the fuzzer): each is
// refused before them, and says why.
TEST_F(Tool, ValuesCgalWouldConvertUncheckedAreRefused)
{
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(p(name), std::ios::binary) << text;
    return p(name);
  };
  const std::string ply_triangle = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                   "property float z\nelement face 1\n";
  const std::string ply_points = "0 0 0\n1 0 0\n0 1 0\n";
  const std::vector<std::pair<std::string, std::string> > bad = {
    {write("face_size.off", "COFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 1 2\n"), "face 0 does not list"},
    {write("keyword_dash.off", "OFF-3 1 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 1 2\n"), "face 0 does not list"},
    {write("counts_line.off", "OFF 1 1 0 0 0 0\n-1 0 0\n3 0 0 0\n"), "face 0 does not list"},
    {write("index_huge.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1e30\n"), "refers to vertex 1e+30"},
    {write("edges.off", "OFF\n3 1 2000000000\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), "edge counts"},
    {write("colour.off", "COFF\n3 1 0\n0 0 0 300 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n3 0 1 2\n"), "colour component 300"},
    {write("colour_real.off", "COFF\n3 1 0\n0 0 0 -0.5 0 0.1\n1 0 0 0 1 0\n0 1 0 0 0 1\n3 0 1 2\n"), "colour component -0.5"},
    {write("colour_index.off", "COFF\n3 1 0\n0 0 0 -7\n1 0 0 -7\n0 1 0 -7\n3 0 1 2\n"), "colour index"},
    {write("colour_two.off", "COFF\n3 1 0\n0 0 0 1 1\n1 0 0 0 1 0\n0 1 0 0 0 1\n3 0 1 2\n"), "2 colour components"},
    {write("colour_missing.off", "COFF\n3 1 0\n0 0 0 1 1 1\n1 0 0\n0 1 0 0 0 1\n3 0 1 2\n"), "vertex 1 has no colour"},
    {write("face_colour.off", "COFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 2 0.5 0.5\n"), "face 0 has a colour component 2 outside 0..1"},
    {write("normal_short.off", "NOFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), "fewer than 6 numbers"},
    {write("textures.off", "STOFF\n3 1 0\n0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n"), "variant 'STOFF'"},
    {write("homogeneous.off", "4OFF\n3 1 0\n0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2\n"), "variant '4OFF'"},
    {write("binary.off", std::string("OFF BINARY\n\0\0\0\3", 15)), "binary OFF"},
    {write("skeleton.off", "SKEL\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), "not an OFF file"},
    // CGAL's PLY reader sizes a list from its count before reading it
    {write("list_count.ply", ply_triangle + "property list int int vertex_indices\nend_header\n" + ply_points +
                               "2000000000 0 1 2\n"),
     "declares a list of 2000000000 entries"},
    {write("list_negative.ply", ply_triangle + "property list int int vertex_indices\nend_header\n" + ply_points +
                                  "-5 0 1 2\n"),
     "declares a list of -5 entries"},
    {write("list_binary.ply", std::string("ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
                                          "property float y\nproperty float z\nelement face 1\n"
                                          "property list uint int vertex_indices\nend_header\n\xff\xff\xff\x7f", 172)),
     "declares a list of 2147483647 entries"},
    {write("list_byte.ply", ply_triangle + "property list char int vertex_indices\nend_header\n" + ply_points +
                              "-5 0 1 2\n"),
     "declares a list of -5 entries"},
    {write("list_real.ply", ply_triangle + "property list float int vertex_indices\nend_header\n" + ply_points +
                              "3 0 1 2\n"),
     "counted by a real number"},
    {write("items.ply", "ply\nformat ascii 1.0\nelement foo 100000000000\nend_header\n"), "100000000000 foo items"},
  };
  for(const auto& [in, reason] : bad)
  {
    const Outcome r = run("extract " + in + " --labels " + p("l.txt"));
    EXPECT_EQ(r.code, 2) << in << ": " << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << in << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(p("l.txt"))) << in;
  }
}

TEST_F(Tool, SizesBeyondDoublePrecisionAreRefused)
{
  // a valid square of two triangles whose squared areas overflow, or vanish
  for(const std::string side : {"1e80", "1e-90"})
  {
    const std::string in = p("square_" + side + ".off");
    std::ofstream(in) << "OFF\n4 2 0\n0 0 0\n" << side << " 0 0\n" << side << ' ' << side << " 0\n0 " << side
                      << " 0\n3 0 1 2\n3 0 2 3\n";
    const Outcome r = run("extract " + in + " --labels " + p("l.txt"));
    EXPECT_EQ(r.code, 3) << side << ": " << r.err;
    EXPECT_NE(r.err.find(side == "1e80" ? "scale the mesh down" : "scale the mesh up"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err; // one line
    EXPECT_FALSE(fs::exists(p("l.txt"))) << side;
  }
  // one vertex far away, on faces whose squared areas are finite: the squared
  // extent squared overflows (found by the fuzzer: every height came out NaN)
  const std::string far = p("far_vertex.off");
  std::ofstream(far) << "OFF\n5 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n1e100 0 0\n3 0 1 2\n3 0 2 3\n3 1 4 2\n";
  const Outcome r = run("extract " + far + " --labels " + p("l.txt"));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("scale the mesh down"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(p("l.txt")));
}

TEST_F(Tool, ClosedMeshIsAnchoredOnItsBackground)
{
  std::ofstream(p("tetra.off")) << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
  const Outcome r = run("extract " + p("tetra.off") + " --labels " + p("l.txt") + " --report " + p("r.json"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(lines(p("l.txt")), std::vector<std::string>(4, "0"));
  const std::string report = slurp(p("r.json"));
  EXPECT_NE(report.find("\"anchoring\": \"background patch\""), std::string::npos) << report;
  EXPECT_NE(report.find("\"relief_found\": false"), std::string::npos) << report;
  // the scale that gave the result: at most the default, half the diagonal (sqrt(3) / 2)
  const std::size_t at = report.find("\"smoothing_scale\": ");
  ASSERT_NE(at, std::string::npos) << report;
  const double scale = std::atof(report.c_str() + at + std::strlen("\"smoothing_scale\": "));
  EXPECT_GT(scale, 0.);
  EXPECT_LE(scale, 0.5 * std::sqrt(3.) + 1e-9);
}

TEST_F(Tool, ComponentsAndRegionOfInterest)
{
  const std::string mesh = generate("--shape several", "several.off");
  Outcome r = run("extract " + mesh + " --components " + p("c.txt") + " --labels " + p("l.txt") + " --report " +
                  p("r.json") + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<std::string> ids = lines(p("c.txt")), labels = lines(p("l.txt"));
  ASSERT_EQ(ids.size(), labels.size());
  int largest = 0;
  for(std::size_t i = 0; i < ids.size(); ++i)
  {
    const int c = std::stoi(ids[i]);
    largest = std::max(largest, c);
    EXPECT_EQ(c > 0, labels[i] == "1") << i;
  }
  EXPECT_EQ(largest, 4);
  const std::string report = slurp(p("r.json"));
  for(const char* key : {"\"components\": [", "\"area\": ", "\"max_height\": ", "\"bbox\": [", "\"confidence\": \"high\""})
    EXPECT_NE(report.find(key), std::string::npos) << key << " in " << report;

  // only the faces in a sphere around the disc (centre (-0.5, -0.45), radius 0.33)
  r = run("extract " + mesh + " --roi-sphere -0.5 -0.45 0 0.5 --components " + p("c2.txt") + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  int largest_in_roi = 0;
  for(const std::string& l : lines(p("c2.txt")))
    largest_in_roi = std::max(largest_in_roi, std::stoi(l));
  EXPECT_EQ(largest_in_roi, 1);

  std::ofstream(p("roi.txt")) << "0 1 2\n999999\n";
  r = run("extract " + mesh + " --roi-vertices " + p("roi.txt") + " --labels " + p("l3.txt"));
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("999999"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(p("l3.txt")));
  r = run("extract " + mesh + " --roi-vertices " + p("roi.txt") + " --roi-sphere 0 0 0 1");
  EXPECT_EQ(r.code, 1) << r.err;
  r = run("extract " + mesh + " --roi-sphere 0 0 0");
  EXPECT_EQ(r.code, 1) << r.err;
}

TEST_F(Tool, ReadsEveryFormat)
{
  const std::string off = generate("--shape disc", "m.off");
  // the same mesh as OBJ, and as STL, which the tool welds back
  const Off_contents mesh = read_off(off);
  const std::size_t nv = mesh.points.size(), nf = mesh.faces.size();
  const auto& pts = mesh.points;
  std::vector<std::array<std::size_t, 3> > tris;
  for(const auto& f : mesh.faces)
  {
    ASSERT_EQ(f[0], 3u);
    tris.push_back({f[1], f[2], f[3]});
  }
  {
    std::ofstream obj(p("m.obj"));
    obj.precision(17);
    for(const auto& q : pts)
      obj << "v " << q[0] << ' ' << q[1] << ' ' << q[2] << '\n';
    for(const auto& t : tris)
      obj << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
    std::ofstream stl(p("m.stl"));
    stl.precision(17);
    stl << "solid m\n";
    for(const auto& t : tris)
    {
      stl << "facet normal 0 0 1\nouter loop\n";
      for(std::size_t v : t)
        stl << "vertex " << pts[v][0] << ' ' << pts[v][1] << ' ' << pts[v][2] << '\n';
      stl << "endloop\nendfacet\n";
    }
    stl << "endsolid m\n";
  }
  ASSERT_EQ(run("extract " + off + " --labels " + p("off.txt")).code, 0);
  ASSERT_EQ(run("extract " + p("m.obj") + " --labels " + p("obj.txt")).code, 0);
  EXPECT_EQ(slurp(p("off.txt")), slurp(p("obj.txt")));
  const Outcome r = run("extract " + p("m.stl") + " --labels " + p("stl.txt") + " --report " + p("stl.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurp(p("stl.json")).find("\"vertices\": " + std::to_string(nv)), std::string::npos);
  // the colour and normal variants of OFF: the same mesh, the same labels
  for(const std::string keyword : {"COFF", "NOFF", "CNOFF"})
  {
    const bool colors = keyword[0] == 'C', normals = keyword.find('N') != std::string::npos;
    std::ofstream variant(p(keyword + ".off"));
    variant.precision(17);
    variant << keyword << ' ' << nv << ' ' << nf << " 0\n";
    for(const auto& q : pts)
      variant << q[0] << ' ' << q[1] << ' ' << q[2] << (normals ? " 0 0 1" : "") << (colors ? " 255 128 0" : "")
              << '\n';
    for(const auto& t : tris)
      variant << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << (colors ? " 0.5 0.5 0.5 1" : "") << '\n';
    variant.close();
    const Outcome v = run("extract " + p(keyword + ".off") + " --labels " + p(keyword + ".txt"));
    ASSERT_EQ(v.code, 0) << keyword << ": " << v.err;
    EXPECT_EQ(slurp(p("off.txt")), slurp(p(keyword + ".txt"))) << keyword;
  }
  // PLY with lists counted by 32-bit integers, which the reader walks before CGAL's
  {
    std::ofstream ply(p("int_counts.ply"));
    ply.precision(17);
    ply << "ply\nformat ascii 1.0\nelement vertex " << nv << "\nproperty double x\nproperty double y\n"
        << "property double z\nelement face " << nf << "\nproperty list int int vertex_indices\nend_header\n";
    for(const auto& q : pts)
      ply << q[0] << ' ' << q[1] << ' ' << q[2] << '\n';
    for(const auto& t : tris)
      ply << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  }
  ASSERT_EQ(run("extract " + p("int_counts.ply") + " --labels " + p("int_counts.txt")).code, 0);
  EXPECT_EQ(slurp(p("off.txt")), slurp(p("int_counts.txt")));
  // PLY through the tool's own output: -o out.ply is readable as input
  ASSERT_EQ(run("extract " + off + " -o " + p("out.ply")).code, 0);
  ASSERT_EQ(run("extract " + p("out.ply") + " --labels " + p("ply.txt")).code, 0);
  EXPECT_EQ(slurp(p("off.txt")), slurp(p("ply.txt")));
}

// Polygons are triangulated over their own corners, inside their outline: an
// L-shaped hexagon gives 4 triangles of total area 3 (an ear across its reflex
// corner would add area). A pentagon with two corners at one point (found by
// the fuzzer to make CGAL's default triangulation write out of bounds) is
// refused or triangulated, and a polygon of 101 corners is refused.
TEST_F(Tool, PolygonsAreTriangulatedWithinTheirOutline)
{
  std::ofstream(p("L.obj")) << "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4 5 6\n";
  const Outcome r = run("extract " + p("L.obj") + " --base " + p("base.off"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("polygonal faces were triangulated"), std::string::npos) << r.err;
  const Off_contents base = read_off(p("base.off"));
  ASSERT_EQ(base.points.size(), 6u);
  ASSERT_EQ(base.faces.size(), 4u);
  const auto& q = base.points;
  double area = 0.;
  for(const auto& f : base.faces)
  {
    ASSERT_EQ(f[0], 3u);
    const std::size_t a = f[1], b = f[2], c = f[3];
    area += 0.5 * std::abs((q[b][0] - q[a][0]) * (q[c][1] - q[a][1]) - (q[c][0] - q[a][0]) * (q[b][1] - q[a][1]));
  }
  EXPECT_NEAR(area, 3., 1e-12);

  std::ofstream(p("pinched.obj")) << "v 0.325725 -0.790098 0\nv 0.777778 -0 0\nv 0.777778 -0 0\nv -1 -0.627947 0\n"
                                     "v 1 -0.777778 0\nf 1 2 3 4 5\n";
  const Outcome pinched = run("extract " + p("pinched.obj") + " --labels " + p("pinched.txt"));
  EXPECT_TRUE(pinched.code == 0 || pinched.code == 2) << pinched.err;

  std::ofstream big(p("big.obj"));
  for(int i = 0; i < 101; ++i)
    big << "v " << std::cos(0.0622 * i) << ' ' << std::sin(0.0622 * i) << " 0\n";
  big << 'f';
  for(int i = 1; i <= 101; ++i)
    big << ' ' << i;
  big << '\n';
  big.close();
  const Outcome refused = run("extract " + p("big.obj") + " --labels " + p("l.txt"));
  EXPECT_EQ(refused.code, 2) << refused.err;
  EXPECT_NE(refused.err.find("101 corners"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(p("l.txt")));
}

TEST_F(Tool, FailureKeepsAnExistingOutputFile)
{
  std::ofstream(p("labels.txt")) << "old\n";
  std::ofstream(p("bad.off")) << "OFF\n3 1 0\n0 0 0\n";
  EXPECT_EQ(run("extract " + p("bad.off") + " --labels " + p("labels.txt")).code, 2);
  EXPECT_EQ(slurp(p("labels.txt")), "old\n");
  // a success replaces it whole, and leaves no temporary file behind
  const std::string in = generate("--shape disc", "good.off");
  ASSERT_EQ(run("extract " + in + " --labels " + p("labels.txt")).code, 0);
  EXPECT_EQ(lines(p("labels.txt")).size(), 2500u);
  for(const auto& entry : fs::directory_iterator(dir))
    EXPECT_NE(entry.path().filename().string().rfind(".labels.txt.", 0), 0u) << entry.path();
}

TEST_F(Tool, SingleTriangleHasNoRelief)
{
  // every vertex is on the boundary, which anchors the base: a valid input with no relief
  std::ofstream(p("one.off")) << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const Outcome r = run("extract " + p("one.off") + " --labels " + p("l.txt") + " --report " + p("r.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(lines(p("l.txt")), std::vector<std::string>({"0", "0", "0"}));
  EXPECT_NE(slurp(p("r.json")).find("\"relief_found\": false"), std::string::npos);
}

TEST_F(Tool, TranslateWritesMeshLabelsAndCorrespondence)
{
  const std::string in = generate("--base plane --shape domes", "in.off");
  const std::string before = slurp(in);
  ASSERT_EQ(run("extract " + in + " --labels " + p("l.txt") + " --quiet").code, 0);
  const auto labels = lines(p("l.txt"));
  // the handle: the relief vertex nearest the middle of the grid
  std::size_t handle = labels.size();
  for(std::size_t k = 0; k < 25 && handle == labels.size(); ++k)
    for(std::size_t i : {1275 - k, 1275 + k})
      if(i < labels.size() && labels[i] == "1")
        handle = i;
  ASSERT_LT(handle, labels.size());
  const Outcome r = run("translate " + in + " --handle " + std::to_string(handle) + " --to -0.05 -0.1 0 -o " +
                        p("out.off") + " --labels " + p("l.txt") + " --labels-out " + p("lo.txt") +
                        " --correspondence " + p("c.txt") + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(in), before);
  const auto out_labels = lines(p("lo.txt"));
  const auto corr = lines(p("c.txt"));
  const std::size_t nv = read_off(p("out.off")).points.size();
  ASSERT_EQ(out_labels.size(), nv);
  ASSERT_EQ(corr.size(), nv);
  std::vector<int> seen(labels.size(), 0);
  std::size_t created = 0;
  for(std::size_t j = 0; j < nv; ++j)
  {
    const long s = std::stol(corr[j]);
    if(s < 0)
    {
      ++created;
      EXPECT_EQ(out_labels[j], "0");
      continue;
    }
    ASSERT_LT(std::size_t(s), labels.size());
    ++seen[std::size_t(s)];
    EXPECT_EQ(out_labels[j], labels[std::size_t(s)]); // labels follow their vertices
  }
  EXPECT_GT(created, 0u); // the vacated footprint
  for(std::size_t i = 0; i < labels.size(); ++i)
  {
    EXPECT_LE(seen[i], 1);
    if(labels[i] == "1")
      EXPECT_EQ(seen[i], 1) << "relief vertex " << i;
  }
  // and the distortion command measures it
  const Outcome m = run("distortion " + in + " " + p("out.off") + " --correspondence " + p("c.txt") + " --labels " +
                        p("l.txt"));
  ASSERT_EQ(m.code, 0) << m.err;
  const std::string json = slurp(p("stdout.txt"));
  EXPECT_NE(json.find("\"valid\": true"), std::string::npos) << json;
  const auto at = json.find("\"edge_length_ratio_sd\": ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_LT(std::stod(json.substr(at + 24)), 0.01);
}

TEST_F(Tool, RotateAndScaleExtractFirst)
{
  const std::string in = generate("--base sphere --shape disc", "in.off");
  const auto truth = lines(in + ".truth");
  std::size_t centre = 0;
  for(std::size_t k = 0; k < 40; ++k)
    if(truth[1275 + k] == "1")
    {
      centre = 1275 + k;
      break;
    }
  ASSERT_GT(centre, 0u);
  Outcome r = run("rotate " + in + " --center " + std::to_string(centre) + " --angle 25 -o " + p("r.ply") + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::file_size(p("r.ply")) > 0);
  r = run("scale " + in + " --center " + std::to_string(centre) + " --factor 0.8 --keep-height -o " + p("s.obj") +
          " --correspondence " + p("c.txt"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("extracted"), std::string::npos) << r.err; // no --labels: it extracted first
  EXPECT_TRUE(fs::exists(p("s.obj")));
}

TEST_F(Tool, RotateCanKeepTheEdgeLengths)
{
  const std::string in = generate("--base saddle --shape disc", "in.off");
  ASSERT_EQ(run("extract " + in + " --labels " + p("l.txt") + " --quiet").code, 0);
  const auto labels = lines(p("l.txt"));
  const auto truth = lines(in + ".truth");
  // the relief vertex nearest the middle of the disc's row range
  std::size_t centre = 0;
  for(std::size_t k = 0; k < 50 && centre == 0; ++k)
    if(labels[1275 + k] == "1")
      centre = 1275 + k;
  ASSERT_GT(centre, 0u);
  auto sd = [&](const std::string& extra) {
    const Outcome r = run("rotate " + in + " --center " + std::to_string(centre) + " --angle 30" + extra + " -o " +
                          p("r.off") + " --labels " + p("l.txt") + " --correspondence " + p("c.txt") + " --quiet");
    EXPECT_EQ(r.code, 0) << r.err;
    const Outcome m = run("distortion " + in + " " + p("r.off") + " --correspondence " + p("c.txt") + " --labels " +
                          p("l.txt"));
    EXPECT_EQ(m.code, 0) << m.err;
    const std::string json = slurp(p("stdout.txt"));
    EXPECT_NE(json.find("\"valid\": true"), std::string::npos) << json;
    const auto at = json.find("\"edge_length_ratio_sd\": ");
    return at == std::string::npos ? 1. : std::stod(json.substr(at + 24));
  };
  const double rigid = sd(""), kept = sd(" --keep-lengths");
  EXPECT_LT(kept, 0.7 * rigid) << rigid << " " << kept;
  // the option belongs to the turn
  EXPECT_EQ(run("scale " + in + " --center " + std::to_string(centre) + " --factor 0.8 --keep-lengths -o " + p("s.off"))
              .code,
            1);
  EXPECT_FALSE(fs::exists(p("s.off")));
}

TEST_F(Tool, EditErrorsExitThreeAndWriteNothing)
{
  const std::string in = generate("--base plane --shape disc", "in.off");
  ASSERT_EQ(run("extract " + in + " --labels " + p("l.txt") + " --quiet").code, 0);
  const auto labels = lines(p("l.txt"));
  std::size_t relief = 0, background = 0;
  for(std::size_t i = 0; i < labels.size(); ++i)
    (labels[i] == "1" ? relief : background) = i;
  const std::string common = " -o " + p("out.off") + " --labels " + p("l.txt") + " --correspondence " + p("c.txt");
  const std::string cases[] = {
    "translate " + in + " --handle " + std::to_string(background) + " --to 0 0 0" + common, // not on the relief
    "translate " + in + " --handle " + std::to_string(relief) + " --to 0 0 2" + common,     // off the surface
    "translate " + in + " --handle " + std::to_string(relief) + " --to 0.98 0.98 0" + common, // across the boundary
    "scale " + in + " --center " + std::to_string(relief) + " --factor 0" + common,         // factor <= 0
    "scale " + in + " --center " + std::to_string(relief) + " --factor -2" + common,
    "rotate " + in + " --center " + std::to_string(background) + " --angle 10" + common};
  for(const std::string& c : cases)
  {
    const Outcome r = run(c);
    EXPECT_EQ(r.code, 3) << c << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err; // one line
    EXPECT_FALSE(fs::exists(p("out.off"))) << c;
    EXPECT_FALSE(fs::exists(p("c.txt"))) << c;
  }
  // bad usage: exit 1
  EXPECT_EQ(run("translate " + in + " --handle 99999 --to 0 0 0 -o " + p("out.off")).code, 1);
  EXPECT_EQ(run("translate " + in + " --handle x --to 0 0 0 -o " + p("out.off")).code, 1);
  EXPECT_EQ(run("rotate " + in + " --center 0 -o " + p("out.off")).code, 1);
  EXPECT_EQ(run("translate " + in + " --handle 0 --to 0 0 0 -o " + in).code, 1);
  EXPECT_EQ(run("distortion " + in + " " + in + " --labels " + p("l.txt")).code, 1);
  EXPECT_FALSE(fs::exists(p("out.off")));
}
