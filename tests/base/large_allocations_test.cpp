// operator new of the executables (base/large_allocations.cpp, linked into this test as into volumetrics):
// a large block comes 2 MiB-aligned and usable to its last byte, small ones as usual, a request that
// cannot be met throws std::bad_alloc, and every block goes back by delete.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <new>
#include <vector>

namespace {

bool aligned2MiB(const void* p) { return reinterpret_cast<std::uintptr_t>(p) % (std::uintptr_t{2} << 20) == 0; }

TEST(LargeAllocations, LargeBlocksAreOnHugePageBoundaries) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer's operator new is kept";
#else
    for (std::size_t mib : {8, 9, 100}) {
        std::vector<std::uint8_t> v(mib << 20, 0);
        EXPECT_TRUE(aligned2MiB(v.data())) << mib << " MiB at " << static_cast<const void*>(v.data());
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
#endif
}

}  // namespace
