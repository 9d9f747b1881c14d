#pragma once
// Per-thread workspaces for a const function that needs mutable scratch (a Simbody State, its
// buffers): acquire() lends one workspace for the duration of a call, creating it with the
// factory when every existing one is lent out. The pool therefore grows to the number of
// threads that call at once and no further; after that warm-up a call allocates nothing (the
// free list's capacity grows with the workspaces). Which workspace a call gets depends on
// scheduling, so a workspace must carry no state that changes results: caches keyed on exact
// inputs are fine. Workspaces are made on first use, so an owner may pass a factory that reads
// members its constructor sets after the pool's.
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace musco {

template <class W>
class WorkspacePool {
 public:
  using Factory = std::function<std::unique_ptr<W>()>;

  explicit WorkspacePool(Factory factory) : factory_(std::move(factory)) {}
  WorkspacePool(const WorkspacePool&) = delete;
  WorkspacePool& operator=(const WorkspacePool&) = delete;

  /// A lent workspace; returned to the pool when destroyed.
  class Lease {
   public:
    Lease(const WorkspacePool& pool, W* w) : pool_(pool), w_(w) {}
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    ~Lease() { pool_.release(w_); }
    W& operator*() const { return *w_; }
    W* operator->() const { return w_; }

   private:
    const WorkspacePool& pool_;
    W* w_;
  };

  Lease acquire() const {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!free_.empty()) {
        W* w = free_.back();
        free_.pop_back();
        return Lease(*this, w);
      }
    }
    std::unique_ptr<W> made = factory_();  // outside the lock: building one can take a while
    std::lock_guard<std::mutex> lock(mutex_);
    W* w = made.get();
    all_.push_back(std::move(made));
    free_.reserve(all_.size());
    return Lease(*this, w);
  }

  /// How many workspaces exist (the most calls that ran at once).
  int size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return static_cast<int>(all_.size());
  }

 private:
  void release(W* w) const {
    std::lock_guard<std::mutex> lock(mutex_);
    free_.push_back(w);
  }

  Factory factory_;
  mutable std::mutex mutex_;
  mutable std::vector<std::unique_ptr<W>> all_;
  mutable std::vector<W*> free_;
};

}  // namespace musco
