#pragma once
// The numbers of one column: either a vector the column owns, or memory it borrows from an owner
// that it keeps alive (a numpy array behind a pandas DataFrame: the Python module hands its float64
// columns over without copying them). Readers index it as they would a std::vector<double>; copies
// share the numbers (a Table copied into a scene does not copy its columns), and the first change
// to a shared or borrowed one copies it into a vector of its own.
#include <algorithm>
#include <compare>
#include <cstddef>
#include <initializer_list>
#include <iterator>
#include <memory>
#include <vector>

namespace vol {

class ColumnValues {
public:
    using value_type = double;

    /// A forward-and-back iterator over the values, stride included.
    class Iterator {
    public:
        using iterator_category = std::random_access_iterator_tag;
        using value_type = double;
        using difference_type = std::ptrdiff_t;
        using pointer = const double*;
        using reference = const double&;

        Iterator() = default;
        Iterator(const double* p, std::ptrdiff_t stride) : p_(p), stride_(stride) {}
        reference operator*() const { return *p_; }
        reference operator[](difference_type n) const { return p_[n * stride_]; }
        Iterator& operator++() { return p_ += stride_, *this; }
        Iterator operator++(int) { Iterator t = *this; ++*this; return t; }
        Iterator& operator--() { return p_ -= stride_, *this; }
        Iterator operator--(int) { Iterator t = *this; --*this; return t; }
        Iterator& operator+=(difference_type n) { return p_ += n * stride_, *this; }
        Iterator& operator-=(difference_type n) { return p_ -= n * stride_, *this; }
        friend Iterator operator+(Iterator a, difference_type n) { return a += n; }
        friend Iterator operator+(difference_type n, Iterator a) { return a += n; }
        friend Iterator operator-(Iterator a, difference_type n) { return a -= n; }
        friend difference_type operator-(const Iterator& a, const Iterator& b) { return (a.p_ - b.p_) / a.stride_; }
        friend bool operator==(const Iterator& a, const Iterator& b) { return a.p_ == b.p_; }
        friend auto operator<=>(const Iterator& a, const Iterator& b) { return (a.p_ - b.p_) * a.stride_ <=> 0; }

    private:
        const double* p_ = nullptr;
        std::ptrdiff_t stride_ = 1;
    };
    using iterator = Iterator;
    using const_iterator = Iterator;

    ColumnValues() = default;
    ColumnValues(std::vector<double> values)  // NOLINT(google-explicit-constructor): a column's values are assigned as vectors
        : owned_(std::make_shared<std::vector<double>>(std::move(values))) {
        pointAtOwned();
    }
    ColumnValues(std::initializer_list<double> values) : ColumnValues(std::vector<double>(values)) {}
    ColumnValues(const ColumnValues&) = default;
    ColumnValues& operator=(const ColumnValues&) = default;
    ColumnValues(ColumnValues&& o) noexcept { *this = std::move(o); }
    ColumnValues& operator=(ColumnValues&& o) noexcept {
        if (this == &o) return *this;
        data_ = o.data_, size_ = o.size_, stride_ = o.stride_;
        owned_ = std::move(o.owned_), borrowed_ = std::move(o.borrowed_);
        o.data_ = nullptr, o.size_ = 0, o.stride_ = 1;
        return *this;
    }

    /// `size` values at `data`, `stride` doubles apart (1: contiguous; negative strides are refused by
    /// the callers), alive while `owner` is.
    static ColumnValues borrow(const double* data, std::size_t size, std::ptrdiff_t stride, std::shared_ptr<const void> owner) {
        ColumnValues v;
        v.data_ = data, v.size_ = size, v.stride_ = stride;
        v.borrowed_ = std::move(owner);
        return v;
    }

    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    double operator[](std::size_t i) const { return data_[static_cast<std::ptrdiff_t>(i) * stride_]; }
    double front() const { return (*this)[0]; }
    double back() const { return (*this)[size_ - 1]; }
    Iterator begin() const { return {data_, stride_}; }
    Iterator end() const { return {data_ + static_cast<std::ptrdiff_t>(size_) * stride_, stride_}; }
    /// Whether the values are memory of someone else's (not copied).
    bool borrowed() const { return borrowed_ != nullptr; }
    /// The first value's address (the values lie stride() doubles apart).
    const double* data() const { return data_; }
    std::ptrdiff_t stride() const { return stride_; }

    // Changes: on values of its own alone (a shared or borrowed column is copied first).
    void push_back(double v) {
        own().push_back(v);
        pointAtOwned();
    }
    void reserve(std::size_t n) {
        own().reserve(n);
        pointAtOwned();
    }
    void resize(std::size_t n, double v = 0.0) {
        own().resize(n, v);
        pointAtOwned();
    }
    void set(std::size_t i, double v) {
        own()[i] = v;
        pointAtOwned();
    }

    friend bool operator==(const ColumnValues& a, const ColumnValues& b) { return a.size_ == b.size_ && std::equal(a.begin(), a.end(), b.begin()); }
    friend bool operator==(const ColumnValues& a, const std::vector<double>& b) { return a.size_ == b.size() && std::equal(a.begin(), a.end(), b.begin()); }

private:
    std::vector<double>& own() {
        if (borrowed_ || !owned_ || owned_.use_count() > 1) {
            auto copy = std::make_shared<std::vector<double>>(begin(), end());
            borrowed_.reset();
            owned_ = std::move(copy);
        }
        return *owned_;
    }
    void pointAtOwned() {
        data_ = owned_->data(), size_ = owned_->size(), stride_ = 1;
    }

    const double* data_ = nullptr;
    std::size_t size_ = 0;
    std::ptrdiff_t stride_ = 1;
    std::shared_ptr<std::vector<double>> owned_;  // shared by copies until one changes
    std::shared_ptr<const void> borrowed_;        // keeps borrowed memory alive
};

}  // namespace vol
