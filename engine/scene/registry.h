// The scene's entity registry, on EnTT's design (EnTT is not packaged for Debian 12): an entity
// is an index with a generation, so a stale id of a destroyed entity never reaches the entity
// that reuses its slot; each component type has one dense pool (a sparse set: the components
// packed in a vector, an index from entity slot to place); a view walks the smallest pool of
// the types asked for and keeps the entities that have them all. Entities are visited in the
// order their components were added, so iteration is deterministic.
#pragma once

#include <cstdint>
#include <memory>
#include <tuple>
#include <typeindex>
#include <unordered_map>
#include <vector>

#include "core/error.h"

namespace shaker::scene {

struct Entity {
  uint32_t index = UINT32_MAX;
  uint32_t generation = 0;
  bool operator==(const Entity&) const = default;
};

inline constexpr Entity kNoEntity{};

class PoolBase {
 public:
  virtual ~PoolBase() = default;
  virtual void remove(uint32_t index) = 0;
};

// Components of one type, packed; `slot_of[index]` is where entity `index`'s component is.
template <typename T>
class Pool final : public PoolBase {
 public:
  bool has(uint32_t index) const { return index < slot_of_.size() && slot_of_[index] != kEmpty; }
  T& get(uint32_t index) { return items_[slot_of_[index]]; }
  const T& get(uint32_t index) const { return items_[slot_of_[index]]; }
  T& add(uint32_t index, T value) {
    if (index >= slot_of_.size()) slot_of_.resize(size_t(index) + 1, kEmpty);
    slot_of_[index] = uint32_t(items_.size());
    items_.push_back(std::move(value));
    owners_.push_back(index);
    return items_.back();
  }
  // The last component moves into the removed one's place (swap and pop).
  void remove(uint32_t index) override {
    if (!has(index)) return;
    const uint32_t slot = slot_of_[index], last = owners_.back();
    items_[slot] = std::move(items_.back());
    owners_[slot] = last;
    slot_of_[last] = slot;
    items_.pop_back();
    owners_.pop_back();
    slot_of_[index] = kEmpty;
  }
  const std::vector<uint32_t>& owners() const { return owners_; }
  size_t size() const { return items_.size(); }

 private:
  static constexpr uint32_t kEmpty = UINT32_MAX;
  std::vector<T> items_;
  std::vector<uint32_t> owners_;
  std::vector<uint32_t> slot_of_;
};

class Registry {
 public:
  Entity create() {
    if (!free_.empty()) {
      const uint32_t index = free_.back();
      free_.pop_back();
      return {index, generations_[index]};
    }
    generations_.push_back(0);
    return {uint32_t(generations_.size() - 1), 0};
  }

  // Removes the entity's components; its id (and every copy of it) is stale from then on.
  void destroy(Entity e) {
    check(e);
    for (auto& [type, pool] : pools_) pool->remove(e.index);
    ++generations_[e.index];
    free_.push_back(e.index);
    ++destroyed_;
  }

  // How many entities were destroyed so far: caches over a pool's order check it.
  size_t destroyed() const { return destroyed_; }

  bool valid(Entity e) const {
    return e.index < generations_.size() && generations_[e.index] == e.generation;
  }

  // Throws shaker::Error for a stale entity or one that has a T already.
  template <typename T>
  T& add(Entity e, T value) {
    check(e);
    Pool<T>& p = pool<T>();
    if (p.has(e.index)) throw Error("the entity already has this component");
    return p.add(e.index, std::move(value));
  }

  template <typename T>
  bool has(Entity e) const {
    const Pool<T>* p = find_pool<T>();
    return valid(e) && p && p->has(e.index);
  }

  // Throws shaker::Error for a stale entity or one without a T.
  template <typename T>
  T& get(Entity e) {
    if (!has<T>(e)) throw Error("the entity has no such component");
    return pool<T>().get(e.index);
  }
  template <typename T>
  const T& get(Entity e) const {
    if (!has<T>(e)) throw Error("the entity has no such component");
    return find_pool<T>()->get(e.index);
  }

  // Calls f(entity, First&, Rest&...) for every entity with all the types, in the order the
  // first type's components were added.
  template <typename First, typename... Rest, typename F>
  void each(F&& f) const {
    const Pool<First>* first = find_pool<First>();
    if (!first) return;
    for (const uint32_t index : first->owners()) {
      const Entity e{index, generations_[index]};
      if ((has<Rest>(e) && ...)) f(e, first->get(index), find_pool<Rest>()->get(index)...);
    }
  }

  // Calls f(entity, T&) for the T components from the `first`-th added on, in order (until a
  // destroy reorders a pool, the k-th added stays the k-th).
  template <typename T, typename F>
  void each_from(size_t first, F&& f) const {
    const Pool<T>* p = find_pool<T>();
    if (!p) return;
    for (size_t k = first; k < p->owners().size(); ++k) {
      const uint32_t index = p->owners()[k];
      f(Entity{index, generations_[index]}, p->get(index));
    }
  }

  // How many entities have a T.
  template <typename T>
  size_t count() const {
    const Pool<T>* p = find_pool<T>();
    return p ? p->size() : 0;
  }

 private:
  void check(Entity e) const {
    if (!valid(e)) throw Error("stale or unknown entity");
  }
  template <typename T>
  Pool<T>& pool() {
    std::unique_ptr<PoolBase>& p = pools_[std::type_index(typeid(T))];
    if (!p) p = std::make_unique<Pool<T>>();
    return static_cast<Pool<T>&>(*p);
  }
  template <typename T>
  const Pool<T>* find_pool() const {
    const auto it = pools_.find(std::type_index(typeid(T)));
    return it == pools_.end() ? nullptr : static_cast<const Pool<T>*>(it->second.get());
  }

  std::vector<uint32_t> generations_;
  std::vector<uint32_t> free_;
  size_t destroyed_ = 0;
  std::unordered_map<std::type_index, std::unique_ptr<PoolBase>> pools_;
};

}  // namespace shaker::scene
