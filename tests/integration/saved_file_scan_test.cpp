// io/saved_file_scan on real files: the camera folder listing the start-up
// reconcile reads, and the displayed size of real libjxl output read back
// from its header (rotated and not), with a clear error for a non-JXL file.

#include "io/saved_file_scan.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "io/jxl_encoder.hpp"
#include "tests/support/process.hpp"

namespace fg {
namespace {

namespace fs = std::filesystem;

void write_jxl(const fs::path& path, std::uint32_t w, std::uint32_t h, Rotation rot) {
    Frame f;
    f.camera = "RGB";
    f.format = PixelFormat::Mono8;
    f.width = w;
    f.height = h;
    f.rotate = rot;
    f.pixels.assign(std::size_t{w} * h, 0);
    for (std::size_t i = 0; i < f.pixels.size(); ++i)
        f.pixels[i] = static_cast<std::uint8_t>(i * 7);
    JxlFrameEncoder encoder;
    const EncodeResult r = encoder.encode(f, JxlSettings{1.0, 1});
    ASSERT_TRUE(r.ok()) << r.error;
    test::write_file(path, std::string(r.bytes.begin(), r.bytes.end()));
}

class SavedFileScan : public ::testing::Test {
  protected:
    test::TempDir dir_{"fg-scan-test"};
    fs::path root() const { return dir_.path(); }
};

TEST_F(SavedFileScan, TheDisplayedSizeComesFromTheJpegXlHeaderAfterItsRotation) {
    write_jxl(root() / "rot.jxl", 67, 41, Rotation::Ccw90);
    write_jxl(root() / "plain.jxl", 67, 41, Rotation::None);
    const SavedFileInfo rot = inspect_saved_file(root() / "rot.jxl");
    EXPECT_EQ(rot.error, "");
    EXPECT_EQ(rot.width, 41u);
    EXPECT_EQ(rot.height, 67u);
    EXPECT_EQ(rot.bytes, fs::file_size(root() / "rot.jxl"));
    const SavedFileInfo plain = inspect_saved_file(root() / "plain.jxl");
    EXPECT_EQ(plain.width, 67u);
    EXPECT_EQ(plain.height, 41u);
}

TEST_F(SavedFileScan, AFileThatIsNotJpegXlHasItsSizeAndAnErrorButNoDimensions) {
    const std::string text = "definitely not a JPEG XL codestream";
    test::write_file(root() / "1.jxl", text);
    const SavedFileInfo info = inspect_saved_file(root() / "1.jxl");
    EXPECT_EQ(info.bytes, text.size());
    EXPECT_EQ(info.width, 0u);
    EXPECT_EQ(info.error, (root() / "1.jxl").string() + ": not a JPEG XL file");
    EXPECT_NE(inspect_saved_file(root() / "missing.jxl").error.find("cannot read"),
              std::string::npos);
}

TEST_F(SavedFileScan, ListsEveryCameraFolderButHiddenOnesSymlinksLooseFilesAndThePanoramas) {
    fs::create_directories(root() / "RGB" / "sub");
    test::write_file(root() / "RGB" / "1.jxl", "a");
    test::write_file(root() / "RGB" / "2.jxl", "b");
    fs::create_directories(root() / "NIR");
    fs::create_directories(root() / ".outbox");
    test::write_file(root() / ".outbox" / "3.jxl", "c");
    test::write_file(root() / "loose.jxl", "d");
    fs::create_directory_symlink(root() / "RGB", root() / "LINK");
    // <root>/panorama/<camera>/: the panoramas, not a camera (docs/delivery.md "Panorama").
    fs::create_directories(root() / "panorama" / "RGB");
    test::write_file(root() / "panorama" / "RGB" / "4.jxl", "e");
    test::write_file(root() / "panorama" / "5.jxl", "f");
    auto listing = list_camera_folders(root());
    for (auto& [camera, names] : listing)
        std::sort(names.begin(), names.end());
    EXPECT_EQ(listing, (std::map<std::string, std::vector<std::string>>{
                           {"NIR", {}}, {"RGB", {"1.jxl", "2.jxl"}}}));
    EXPECT_TRUE(list_camera_folders(root() / "nope").empty());
}

}  // namespace
}  // namespace fg
