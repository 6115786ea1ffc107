// operator new of the executables (base/large_allocations.cpp, linked into this test as into volumetrics):
// a large block comes 2 MiB-aligned and usable to its last byte, small ones as usual, a request that
// cannot be met throws std::bad_alloc, and every block goes back by delete.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <new>
#include <string>
#include <vector>

namespace {

bool aligned2MiB(const void* p) { return reinterpret_cast<std::uintptr_t>(p) % (std::uintptr_t{2} << 20) == 0; }

// The VmFlags of the mapping that holds `p` (/proc/self/smaps), "" when none is found.
std::string vmFlagsAt(const void* p) {
    std::ifstream smaps("/proc/self/smaps");
    const auto at = reinterpret_cast<std::uintptr_t>(p);
    bool inside = false;
    for (std::string line; std::getline(smaps, line);) {
        unsigned long lo = 0, hi = 0;
        if (std::sscanf(line.c_str(), "%lx-%lx ", &lo, &hi) == 2 && line.find(':') > line.find(' ')) inside = at >= lo && at < hi;
        else if (inside && line.starts_with("VmFlags:")) return line;
    }
    return "";
}

TEST(LargeAllocations, LargeBlocksAreOnHugePageBoundaries) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer's operator new is kept";
#else
    for (std::size_t mib : {8, 9, 100}) {
        std::vector<std::uint8_t> v(mib << 20, 0);
        EXPECT_TRUE(aligned2MiB(v.data())) << mib << " MiB at " << static_cast<const void*>(v.data());
        // advised for huge pages (the kernel has them: MADV_HUGEPAGE sets the mapping's "hg" flag)
        if (std::filesystem::exists("/sys/kernel/mm/transparent_hugepage/enabled")) {
            EXPECT_NE(vmFlagsAt(v.data()).find(" hg"), std::string::npos) << vmFlagsAt(v.data());
        }
        v.back() = 7;  // the last byte is there
        v[v.size() / 2] = 3;
        EXPECT_EQ(v.back() + v[v.size() / 2], 10);
    }
    auto odd = std::make_unique<std::uint8_t[]>((8u << 20) + 1);  // rounded up inside, not for the caller
    odd[8u << 20] = 1;
    EXPECT_TRUE(aligned2MiB(odd.get()));
#endif
}

TEST(LargeAllocations, SmallBlocksAndFailuresAsUsual) {
    std::vector<std::unique_ptr<int>> many;
    for (int i = 0; i < 10000; ++i) many.push_back(std::make_unique<int>(i));
    long sum = 0;
    for (const auto& p : many) sum += *p;
    EXPECT_EQ(sum, 10000L * 9999 / 2);
    void* zero = ::operator new(0);  // a unique non-null pointer
    EXPECT_NE(zero, nullptr);
    ::operator delete(zero);
#if !defined(__SANITIZE_ADDRESS__)  // (AddressSanitizer reports a request that large as an error)
    const std::size_t huge = std::size_t{1} << 60;
    EXPECT_THROW((void)::operator new(huge), std::bad_alloc);
    EXPECT_THROW((void)::operator new[](huge), std::bad_alloc);
    EXPECT_EQ(::operator new(huge, std::nothrow), nullptr);
    volatile std::size_t most = SIZE_MAX;  // (volatile: not a constant the compiler warns of)
    EXPECT_THROW((void)::operator new(most), std::bad_alloc);  // not rounded up to a tiny block
    EXPECT_THROW((void)::operator new(most - 4096), std::bad_alloc);
#endif
}

}  // namespace
