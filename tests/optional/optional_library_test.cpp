// The libraries opened at their first use (optional/shared_library.h): not loaded until then
// (each test runs in a process of its own), loaded and working after, and a library or function
// that is not there gets a message that says what it is needed for and which package has it.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "hsri3d/optional/cairo_library.h"
#include "hsri3d/optional/gif_library.h"
#include "hsri3d/optional/zip_library.h"
#include "hsri3d_optional_libraries.h"
#ifdef HSRI3D_HAVE_MPI
#include "hsri3d/optional/mpi_library.h"
#endif

namespace hsri3d::optional {
namespace {

namespace fs = std::filesystem;

TEST(OptionalLibrary, CairoIsOpenedAtItsFirstCallAndDraws) {
  ASSERT_FALSE(loaded(kCairoLibrary.soname)) << "opened before its first use";
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 4, 3);
  EXPECT_TRUE(loaded(kCairoLibrary.soname));
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  cairo_t* cr = cairo_create(s);
  cairo_set_source_rgb(cr, 1.0, 0.0, 0.0);
  cairo_paint(cr);
  cairo_destroy(cr);
  cairo_surface_flush(s);
  EXPECT_EQ(cairo_image_surface_get_width(s), 4);
  EXPECT_EQ(cairo_image_surface_get_height(s), 3);
  // ARGB32 in native byte order: opaque red is 0xffff0000 in every pixel
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) {
      std::uint32_t pixel;
      std::memcpy(&pixel, data + y * stride + 4 * x, 4);
      EXPECT_EQ(pixel, 0xffff0000u) << x << ", " << y;
    }
  cairo_surface_destroy(s);
  EXPECT_STREQ(cairo_status_to_string(CAIRO_STATUS_NO_MEMORY), "out of memory");
}

TEST(OptionalLibrary, GiflibIsOpenedAtItsFirstCall) {
  ASSERT_FALSE(loaded(kGifLibrary.soname)) << "opened before its first use";
  EXPECT_STREQ(GifErrorString(E_GIF_ERR_OPEN_FAILED), "Failed to open given file");
  EXPECT_TRUE(loaded(kGifLibrary.soname));
}

TEST(OptionalLibrary, LibzipIsOpenedAtItsFirstCallAndRoundTripsAFile) {
  ASSERT_FALSE(loaded(kZipLibrary.soname)) << "opened before its first use";
  const fs::path dir = fs::temp_directory_path() / "hsri3d_optional_zip";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string text = "ISO-MME 1.6\nnumber of channels :1\n";
  std::ofstream(dir / "set.mme", std::ios::binary) << text;
  int err = 0;
  zip_t* z = zip_open((dir / "set.zip").c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  EXPECT_TRUE(loaded(kZipLibrary.soname));
  ASSERT_NE(z, nullptr) << err;
  zip_source_t* src = zip_source_file(z, (dir / "set.mme").c_str(), 0, -1);
  ASSERT_NE(src, nullptr);
  ASSERT_EQ(zip_file_add(z, "set/set.mme", src, ZIP_FL_OVERWRITE), 0);
  ASSERT_EQ(zip_close(z), 0);

  z = zip_open((dir / "set.zip").c_str(), ZIP_RDONLY, &err);
  ASSERT_NE(z, nullptr) << err;
  ASSERT_EQ(zip_get_num_entries(z, 0), 1);
  zip_stat_t st;
  ASSERT_EQ(zip_stat_index(z, 0, 0, &st), 0);
  EXPECT_STREQ(st.name, "set/set.mme");
  EXPECT_EQ(st.size, text.size());
  zip_file_t* f = zip_fopen_index(z, 0, 0);
  ASSERT_NE(f, nullptr);
  std::string back(text.size(), '\0');
  EXPECT_EQ(zip_fread(f, back.data(), back.size()), static_cast<zip_int64_t>(text.size()));
  EXPECT_EQ(back, text);
  zip_fclose(f);
  zip_close(z);
  fs::remove_all(dir);
}

#ifdef HSRI3D_HAVE_MPI
TEST(OptionalLibrary, MpiIsOpenedAtItsFirstUseWithItsPredefinedHandles) {
  ASSERT_FALSE(loaded(kMpiLibrary.soname)) << "opened before its first use";
  // MPI_COMM_WORLD is, in OpenMPI, the address of an object inside libmpi: looking it up opens
  // the library (no MPI call is made before MPI_Init).
  const MPI_Comm world = MPI_COMM_WORLD;
  EXPECT_TRUE(loaded(kMpiLibrary.soname));
  EXPECT_NE(world, MPI_Comm{});
  EXPECT_NE(static_cast<const void*>(MPI_CHAR), static_cast<const void*>(MPI_UINT64_T));
  EXPECT_NE(MPI_Init, nullptr);  // the table entry the call MPI_Init(...) goes through
}
#endif

TEST(OptionalLibrary, AMissingLibrarySaysWhatItIsForAndWhichPackageHasIt) {
  const LibraryName absent{"libhsri3d-absent.so.7", "/nonexistent/libhsri3d-absent.so.7",
                           "the absent feature", "libhsri3d-absent7"};
  try {
    SharedLibrary::open(absent);
    FAIL() << "opened a library that is not there";
  } catch (const OptionalLibraryError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("the absent feature need libhsri3d-absent.so.7 (Debian's "
                      "libhsri3d-absent7), which could not be loaded: ",
                      0),
              0u)
        << m;
    EXPECT_NE(m.find("libhsri3d-absent.so.7: cannot open shared object file"), std::string::npos)
        << m;
  }
}

TEST(OptionalLibrary, AMissingFunctionNamesTheLibraryAndTheFunction) {
  const SharedLibrary cairo = SharedLibrary::open(kCairoLibrary);
  EXPECT_NE(cairo.symbol("cairo_create"), nullptr);
  try {
    cairo.symbol("cairo_no_such_function");
    FAIL() << "found a function that is not there";
  } catch (const OptionalLibraryError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(std::string(kCairoLibrary.soname) +
                          " (pictures and plots) has no cairo_no_such_function: ",
                      0),
              0u)
        << m;
    EXPECT_NE(m.find("is not the version hsri3d was built with"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace hsri3d::optional
