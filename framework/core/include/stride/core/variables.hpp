/// \file
/// Decision variables as named blocks.
///
/// The solver sees one vector x ∈ R^n. Plugins never see column numbers: a component (or a term)
/// declares a named block with a maximum size (`qdd`, `contact_wrenches`, `cop`, `footsteps`), sets its
/// current size each cycle (contact switches, footsteps entering the preview), and terms write their rows
/// per block. Each cycle the core lays the blocks out in declaration order:
///
///   x = [ block_0 (size_0) | block_1 (size_1) | … ],   offset_i = Σ_{j<i} size_j,   n = Σ size_i ≤ Σ max_i
#pragma once

#include <string>
#include <vector>

namespace stride::core {

/// One named block of decision variables.
struct VariableBlock {
  std::string name;
  std::string owner;  ///< name of the component or term that declared it
  int max_size = 0;   ///< capacity (columns reserved for it)
  int size = 0;       ///< size this cycle, 0 ≤ size ≤ max_size
  int offset = 0;     ///< first column this cycle (set by the core after the components' update)
};

/// All blocks of a controller, in declaration order. Owned by the core; plugins hold `VariableRef`s.
class VariableTable {
 public:
  /// Adds a block (throws std::invalid_argument on a duplicate name or a negative size).
  int declare(std::string name, std::string owner, int max_size, int initial_size);
  /// Index of the block `name`, -1 if none.
  int find(const std::string& name) const;
  /// Recomputes the offsets from the current sizes; returns n = Σ size.
  int layout();
  int count() const { return static_cast<int>(blocks_.size()); }
  int maxTotal() const;
  int total() const { return total_; }
  const VariableBlock& operator[](int i) const { return blocks_[static_cast<std::size_t>(i)]; }
  VariableBlock& operator[](int i) { return blocks_[static_cast<std::size_t>(i)]; }
  /// Comma-separated block names, for messages.
  std::string names() const;

 private:
  std::vector<VariableBlock> blocks_;
  int total_ = 0;
};

/// Read-only handle on a block: its current size and first column. Cheap to copy; valid as long as the
/// controller that created it.
class VariableRef {
 public:
  VariableRef() = default;
  VariableRef(const VariableTable* table, int id) : table_(table), id_(id) {}
  bool valid() const { return table_ != nullptr; }
  int id() const { return id_; }
  const std::string& name() const { return block().name; }
  /// Size this cycle.
  int size() const { return block().size; }
  int maxSize() const { return block().max_size; }
  /// First column of the block in x this cycle.
  int offset() const { return block().offset; }
  bool operator==(const VariableRef& o) const { return table_ == o.table_ && id_ == o.id_; }

 protected:
  const VariableBlock& block() const { return (*table_)[id_]; }
  const VariableTable* table_ = nullptr;
  int id_ = -1;
};

/// Handle given to the declaring object: it may also change the block's size (in `update()`).
class VariableHandle : public VariableRef {
 public:
  VariableHandle() = default;
  VariableHandle(VariableTable* table, int id) : VariableRef(table, id), mutable_(table) {}
  /// Sets the size for this cycle (0 ≤ n ≤ maxSize(), else std::out_of_range).
  void resize(int n);

 private:
  VariableTable* mutable_ = nullptr;
};

}  // namespace stride::core
