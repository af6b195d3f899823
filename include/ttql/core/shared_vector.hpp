// A vector held once and shared by its copies until one of them changes it (copy on write).
#pragma once
#include <cstddef>
#include <initializer_list>
#include <memory>
#include <utility>
#include <vector>

namespace ttql {

// Why: Proposition 1's corner MDPs (P_i, r_j, gamma_k) are copies of the pair's MDPs with
// components swapped; sharing keeps one copy of each P and r instead of eight (a 10^6-state
// MDP's rows are several GB of GMP rationals). Reading is const and never copies. The
// mutators (push_back, emplace_back, reserve, edit) first copy the elements if another
// SharedVector holds them, so a change never reaches another copy. Not for concurrent
// mutation; concurrent reading is safe.
template <class T>
class SharedVector {
 public:
  SharedVector() : items_(std::make_shared<std::vector<T>>()) {}
  SharedVector(std::vector<T> items) : items_(std::make_shared<std::vector<T>>(std::move(items))) {}
  SharedVector(std::initializer_list<T> items) : items_(std::make_shared<std::vector<T>>(items)) {}
  SharedVector(const SharedVector&) = default;
  SharedVector& operator=(const SharedVector&) = default;
  // A moved-from SharedVector is empty, as a moved-from std::vector is in practice (never null).
  SharedVector(SharedVector&& other) : items_(std::move(other.items_)) { other.items_ = std::make_shared<std::vector<T>>(); }
  SharedVector& operator=(SharedVector&& other) {
    if (this != &other) {
      items_ = std::move(other.items_);
      other.items_ = std::make_shared<std::vector<T>>();
    }
    return *this;
  }

  const T& operator[](std::size_t k) const { return (*items_)[k]; }
  std::size_t size() const { return items_->size(); }
  bool empty() const { return items_->empty(); }
  typename std::vector<T>::const_iterator begin() const { return items_->cbegin(); }
  typename std::vector<T>::const_iterator end() const { return items_->cend(); }
  // True iff both hold the very same elements (then they are equal without comparing them).
  bool shares_with(const SharedVector& other) const { return items_ == other.items_; }
  bool operator==(const SharedVector& other) const { return shares_with(other) || *items_ == *other.items_; }

  void reserve(std::size_t n) { edit().reserve(n); }
  void push_back(T item) { edit().push_back(std::move(item)); }
  template <class... Args>
  T& emplace_back(Args&&... args) { return edit().emplace_back(std::forward<Args>(args)...); }
  // The elements for writing in place, copied first if they are shared. The reference is
  // good until this SharedVector is next copied: a copy shares the storage it points into, so
  // call edit() again after one (never keep the reference across a copy).
  std::vector<T>& edit() {
    if (items_.use_count() > 1) items_ = std::make_shared<std::vector<T>>(*items_);
    return *items_;
  }

 private:
  std::shared_ptr<std::vector<T>> items_;
};

}  // namespace ttql
