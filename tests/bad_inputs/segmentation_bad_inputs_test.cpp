// Bad segmentation inputs (issue 18): points files, images and setups a user might give `kneesim segment`. Each is
// an error naming the file (and line) and the fix, or, for a slice without cartilage, a note naming the slice while
// the volume goes on.
#include "BadInputCase.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using kneesim::test::BadInputCase;

namespace {

// A MetaImage of 4 x 16 x 16 voxels (1.5 x 0.5 x 0.5 mm), all 100, with the given direction cosines.
std::vector<std::pair<std::string, std::string>> image(const std::string& direction = "1 0 0 0 1 0 0 0 1") {
  const std::string raw(4 * 16 * 16 * sizeof(float), '\0');
  std::string header = "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\n"
                       "TransformMatrix = " + direction + "\nOffset = 0 0 0\nElementSpacing = 1.5 0.5 0.5\nDimSize = 4 16 16\n"
                       "ElementType = MET_FLOAT\nElementDataFile = knee.raw\n";
  return {{"knee.mhd", header}, {"knee.raw", raw}};
}

std::string setup(const std::string& extra = "") {
  return "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\">\n<SegmentationTool name=\"s\">\n<image_file>knee.mhd</image_file>\n"
         "<points_file>points.csv</points_file>\n" + extra + "</SegmentationTool>\n</OpenSimDocument>\n";
}

const std::string kHeader = "cartilage,slice,point,x_mm,y_mm,z_mm\n";
const std::string kSlice1 = "femoral,1,anterior,1.5,6,2\nfemoral,1,centre,1.5,4,4\nfemoral,1,posterior,1.5,2,2\n";

std::vector<std::pair<std::string, std::string>> with(std::vector<std::pair<std::string, std::string>> files,
                                                      std::vector<std::pair<std::string, std::string>> more) {
  files.insert(files.end(), more.begin(), more.end());
  return files;
}

}  // namespace

TEST_CASE("BadSegmentationInputsAreErrorsNamingTheFileLineAndFix", "[segmentation][bad_input]") {
  const std::string run = "segment setup.xml";
  const std::vector<BadInputCase> cases = {
      {"a key slice without its posterior point",
       with(image(), {{"setup.xml", setup()}, {"points.csv", kHeader + "femoral,1,anterior,1.5,6,2\nfemoral,1,centre,1.5,4,4\n"}}), run, 1,
       {"points.csv:2", "no posterior point", "give all three points"}},
      {"a points file without its header", with(image(), {{"setup.xml", setup()}, {"points.csv", kSlice1}}), run, 1,
       {"points.csv:1", "header"}},
      {"an unknown cartilage name", with(image(), {{"setup.xml", setup()}, {"points.csv", kHeader + "meniscus,1,centre,1.5,4,4\n"}}), run, 1,
       {"points.csv:2", "use femoral, tibial or patellar"}},
      {"points outside the image",
       with(image(), {{"setup.xml", setup()}, {"points.csv", kHeader + "femoral,1,anterior,1.5,60,2\nfemoral,1,centre,1.5,4,4\nfemoral,1,posterior,1.5,2,2\n"}}),
       run, 1, {"points.csv:2", "outside the image"}},
      {"points on another slice than stated",
       with(image(), {{"setup.xml", setup()}, {"points.csv", kHeader + "femoral,3,anterior,1.5,6,2\nfemoral,3,centre,1.5,4,4\nfemoral,3,posterior,1.5,2,2\n"}}),
       run, 1, {"points.csv:2", "lies on slice 1", "not on slice 3"}},
      {"a slice index past the image", with(image(), {{"setup.xml", setup()}, {"points.csv", kHeader + "femoral,9,centre,1.5,4,4\nfemoral,9,anterior,1.5,6,2\nfemoral,9,posterior,1.5,2,2\n"}}),
       run, 1, {"points.csv:2", "has 4 slices"}},
      {"the centre point on the anterior point",
       with(image(), {{"setup.xml", setup()}, {"points.csv", kHeader + "femoral,1,anterior,1.5,4,4\nfemoral,1,centre,1.5,4,4\nfemoral,1,posterior,1.5,2,2\n"}}),
       run, 1, {"points.csv:2", "anterior and centre points are 0", "the bone's centre"}},
      {"an image that is not sagittal (axes 45 degrees off left-right)",
       with(image("0.7071068 0.7071068 0 -0.7071068 0.7071068 0 0 0 1"), {{"setup.xml", setup()}, {"points.csv", kHeader + kSlice1}}), run, 1,
       {"knee.mhd", "is not sagittal", "resample"}},
      {"an image file that does not exist", {{"setup.xml", setup()}, {"points.csv", kHeader + kSlice1}}, run, 1, {"knee.mhd", "does not exist"}},
      {"a uniform image: no cartilage on any slice", with(image(), {{"setup.xml", setup()}, {"points.csv", kHeader + kSlice1}}), run, 1,
       {"no femoral cartilage was found", "check its points"}},
      {"too few rays", with(image(), {{"setup.xml", setup("<rays_per_slice>2</rays_per_slice>\n")}, {"points.csv", kHeader + kSlice1}}), run, 1,
       {"setup.xml:6", "rays_per_slice must be >= 3"}},
      {"an unknown knee side", with(image(), {{"setup.xml", setup("<knee_side>middle</knee_side>\n")}, {"points.csv", kHeader + kSlice1}}), run, 1,
       {"setup.xml:6", "middle"}},
      {"segment without a setup", {}, "segment", 1, {"usage: kneesim segment SETUP.xml"}},
      // kneesim mr-model (host/MrModelCommand.h): checked before anything is segmented or written.
      {"mr-model with femoral points only", with(image(), {{"setup.xml", setup()}, {"points.csv", kHeader + kSlice1}}), "mr-model setup.xml out", 1,
       {"points.csv", "no tibial key slices", "femoral and the tibial"}, {}, {"out/mr_knee.osim"}},
      {"mr-model without its output folder", with(image(), {{"setup.xml", setup()}, {"points.csv", kHeader + kSlice1}}), "mr-model setup.xml", 1,
       {"usage: kneesim mr-model SEGMENT_SETUP.xml OUT_FOLDER"}},
      {"mr-model with an unknown option", with(image(), {{"setup.xml", setup()}, {"points.csv", kHeader + kSlice1}}),
       "mr-model setup.xml out --frobnicate 1", 1, {"unknown option --frobnicate"}},
  };
  for (const auto& c : cases) kneesim::test::checkBadInput(c, KNEESIM_BINARY);
}
