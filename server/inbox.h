#pragma once
// A list that threads push onto without a lock (a compare-and-swap of its head: a pusher
// never waits for another thread, only retries when a push or a take came in between)
// and that a reader takes whole, in push order. The engine's thread pushes each patch's
// outcome into the store's (snapshot_store.h) and the request threads take them into
// the ledger under a lock the engine never touches.
#include <atomic>
#include <memory>
#include <utility>
#include <vector>

namespace csl::server {

template <class T>
class Inbox {
 public:
  Inbox() = default;
  Inbox(const Inbox&) = delete;
  Inbox& operator=(const Inbox&) = delete;
  ~Inbox() { (void)take(); }

  void push(T value) {
    auto node = std::make_unique<Node>(Node{std::move(value), head_.load(std::memory_order_relaxed)});
    while (!head_.compare_exchange_weak(node->next, node.get(), std::memory_order_release,
                                        std::memory_order_relaxed)) {
    }
    (void)node.release();  // owned by the list now; take() owns it again
  }

  // Everything pushed so far, the oldest first; the list is empty after.
  [[nodiscard]] std::vector<T> take() {
    std::unique_ptr<Node> node(head_.exchange(nullptr, std::memory_order_acquire));
    std::vector<T> out;
    while (node) {
      out.push_back(std::move(node->value));
      node.reset(node->next);
    }
    return {std::make_move_iterator(out.rbegin()), std::make_move_iterator(out.rend())};
  }

 private:
  struct Node {
    T value;
    Node* next;  // not owning while in the list (see take)
  };
  std::atomic<Node*> head_{nullptr};
};

}  // namespace csl::server
