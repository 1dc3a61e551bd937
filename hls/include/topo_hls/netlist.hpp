// The netlist that a symbolic run of the kernel records: every operation, register and ROM read
// of one step() becomes a node. The Verilog writer (hls/gen/verilog.cpp) prints it.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "topo_hls/ops.hpp"  // Op, the operations of the nodes

namespace topo::hls {


struct Node {
  Node(Op o, int w) : op(o), width(w) {}
  Op op;
  int width;
  int a = -1, b = -1, c = -1;  // operand node ids
  std::uint64_t value = 0;     // constant value
  int lo = 0;                  // slice offset
  int index = -1;              // port, register or ROM index, by op
  std::string label;           // name given by the kernel (name()), may be empty
};

struct PortInfo {
  std::string name;     // without _i / _o suffix
  int width;
  std::string comment;
  int node;             // input: its node; output: the node that drives it
};

struct RegInfo {
  std::string name;     // without _q / _d suffix
  int width;
  std::string comment;
  int q_node;
  int d_node = -1;
  bool reset = true;    // cleared by the synchronous reset; false: a pure pipeline stage
  bool keep = false;    // a replica synthesis must not merge with registers of the same input
  std::uint64_t reset_value = 0;  // loaded by the synchronous reset
  // The kernel's register may be wider: this one holds the bits `kernel_bits` of it, in order,
  // and the others are the constants `kernel_constants` (topo_hls/constant_bits.hpp). 0: it
  // is the kernel's register.
  int kernel_width = 0;
  std::uint64_t kernel_bits = 0;
  std::uint64_t kernel_constants = 0;
};

// A register of the kernel whose every bit is a constant (topo_hls/constant_bits.hpp): no
// register of the netlist, its users read `value`.
struct ConstantRegInfo {
  std::string name;
  int width;
  std::string comment;
  std::uint64_t value;
};

struct RomInfo {
  std::string name;
  std::string comment;
  int addr_bits;
  int data_bits;
  std::vector<std::uint64_t> words;
  std::vector<std::string> word_labels;
};

// A memory of the kernel (ram.hpp): 2^addr_bits words of data_bits bits, one write port, read
// ports by mem_read. It has no reset: its contents count only with valid bits kept elsewhere.
struct MemInfo {
  std::string name;
  std::string comment;
  int addr_bits;
  int data_bits;
  int we = -1;     // write port: enable, address and data nodes (-1 until set_write)
  int waddr = -1;
  int wdata = -1;
};

class Netlist {
 public:
  // Node constructors; each folds constants and reuses an identical existing node.
  int input(const std::string& name, int width, const std::string& comment);
  int reg(const std::string& name, int width, const std::string& comment, bool reset = true,
          bool keep = false, std::uint64_t reset_value = 0);
  void set_next(int reg_index, int d_node);
  // The register holds the bits `bits` of a kernel register `kernel_width` wide, whose other
  // bits are `constants` (RegInfo).
  void set_kernel_bits(int reg_index, int kernel_width, std::uint64_t bits,
                       std::uint64_t constants);
  // A kernel register that is a constant: returns the constant's node.
  int constant_register(const std::string& name, int width, const std::string& comment,
                        std::uint64_t value);
  void output(const std::string& name, int node, const std::string& comment);
  int constant(int width, std::uint64_t value);
  int unary(Op op, int width, int a);
  int binary(Op op, int width, int a, int b);
  int mux(int sel, int a, int b);
  // mux(load, x, q) as the next state of the register q with the enable `load`: marked, so that
  // the writer prints `if (load) q <= x`. The mark stays with the node (it may fold into x or q).
  int enable_mux(int load, int x, int q);
  bool is_enable_mux(int node) const { return enable_muxes_.count(node) != 0; }
  int slice(int width, int a, int lo);
  int shift_left(int a, int b);
  int concat(int hi, int lo);
  int rom_read(int rom_index, int addr);
  // Returns its index. The same words at the same widths return the first ROM of that content
  // (whatever its name); a name already used for other contents throws std::logic_error.
  int add_rom(RomInfo rom);
  int add_memory(const std::string& name, int addr_bits, int data_bits,
                 const std::string& comment);  // returns its index
  int mem_read(int mem_index, int addr);
  // The memory's one write port: at the clock edge, mem[waddr] <= wdata when we.
  void set_write(int mem_index, int we, int waddr, int wdata);
  void label(int node, const std::string& name);

  // With folding off, every operation is recorded as written (identical nodes are still
  // shared): the unsimplified netlist that tests evaluate beside the folded one.
  void set_folding(bool on) { folding_ = on; }
  bool folding() const { return folding_; }

  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<PortInfo>& inputs() const { return inputs_; }
  const std::vector<PortInfo>& outputs() const { return outputs_; }
  const std::vector<RegInfo>& regs() const { return regs_; }
  const std::vector<ConstantRegInfo>& constant_regs() const { return constant_regs_; }
  const std::vector<RomInfo>& roms() const { return roms_; }
  const std::vector<MemInfo>& memories() const { return memories_; }

  // Checks that every register has a next state, every memory a write port and every node is
  // well formed; throws
  // std::logic_error naming the first problem.
  void check() const;

 private:
  int intern(const Node& node);
  bool is_const(int id) const { return nodes_[id].op == Op::constant; }
  std::uint64_t cval(int id) const { return nodes_[id].value; }
  int fold_binary(Op op, int width, int a, int b);
  int fold_constants(const Node& n);
  int make(const Node& n);
  void check_width(Op op, int width, int operand_width) const;

  std::vector<Node> nodes_;
  std::map<std::tuple<int, int, int, int, int, std::uint64_t, int, int>, int> unique_;
  std::vector<PortInfo> inputs_;
  std::vector<PortInfo> outputs_;
  std::vector<RegInfo> regs_;
  std::vector<ConstantRegInfo> constant_regs_;
  std::vector<RomInfo> roms_;
  std::vector<MemInfo> memories_;
  std::set<int> enable_muxes_;
  bool folding_ = true;
};

// The nodes whose value can reach a register, an output or a memory port (the others are
// left over from recording and use nothing).
std::vector<bool> reachable_nodes(const Netlist& net);

// The netlist that sym<W> operations record into while a Recording is alive.
Netlist& current_netlist();

class Recording {
 public:
  explicit Recording(Netlist& netlist);
  ~Recording();
  Recording(const Recording&) = delete;
  Recording& operator=(const Recording&) = delete;

 private:
  Netlist* previous_;
};

}  // namespace topo::hls
