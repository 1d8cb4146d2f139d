#pragma once
// Vectors of 16 floats (one AVX-512 register) as GCC's vector extension
// writes them, for the exact kernels of layered.cpp and layered_batch.cpp:
// each lane gets exactly the float operations written (no contraction:
// the build has -ffp-contract=off), and the same source compiles for
// AVX-512 (a target attribute on the caller) and for any other CPU.
#include <algorithm>
#include <cstring>
#include <memory>
#include <new>

// Vectors as arguments of inline functions compiled for a target without
// AVX-512: GCC notes the ABI, which nothing here exposes.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace nets {
namespace vec16 {

constexpr int kWidth = 16;
typedef float V __attribute__((vector_size(kWidth * sizeof(float))));
typedef int VMask __attribute__((vector_size(kWidth * sizeof(int))));
typedef double VD __attribute__((vector_size(kWidth * sizeof(double))));

inline int padded(int n) { return (n + kWidth - 1) / kWidth * kWidth; }

#define NETS_INLINE __attribute__((always_inline)) inline

// Unaligned access through the vector type itself (not memcpy, whose char
// accesses could alias anything and make every field be read again).
typedef float VUnaligned __attribute__((vector_size(kWidth * sizeof(float)), aligned(sizeof(float))));
NETS_INLINE V load(const float* p) { return *reinterpret_cast<const VUnaligned*>(p); }
NETS_INLINE void store(float* p, V v) { *reinterpret_cast<VUnaligned*>(p) = v; }
// The lanes whose float holds any bit set (the `active` masks).
NETS_INLINE VMask load_mask(const float* p) {
  VMask m;
  std::memcpy(&m, p, sizeof m);
  return m != 0;
}

// A float array on 64-byte boundaries (one vector), its length a multiple
// of the vector width, padding zero.
class Floats {
 public:
  void assign(int n) {
    size_ = padded(n);
    data_.reset(new (std::align_val_t(64)) float[size_ > 0 ? size_ : 1]);
    std::fill(data_.get(), data_.get() + size_, 0.0f);
  }
  float* data() { return data_.get(); }
  const float* data() const { return data_.get(); }
  float& operator[](int i) { return data_[i]; }
  float operator[](int i) const { return data_[i]; }
  void zero() { std::fill(data_.get(), data_.get() + size_, 0.0f); }
  int size() const { return size_; }

 private:
  struct Free {
    void operator()(float* p) const { ::operator delete[](p, std::align_val_t(64)); }
  };
  std::unique_ptr<float[], Free> data_;
  int size_ = 0;
};

}  // namespace vec16
}  // namespace nets
