// Checker for the proof that the board's counters saturate: the counter's output follows its
// events Latency cycles late (the counter is pipelined, see board/topo_veto_board_counter.v);
// from one step to the next it either stays, or grows by exactly one (an event Latency cycles
// ago), or (clear) returns to zero at once; at all ones it stays at all ones until
// cleared. So a count never wraps silently, never skips and never loses an event.

module counter_checker #(
  // Set by each proof (CMakeLists.txt): the board's widths, read from the board top, and
  // width 5 / segment 2, where a wrap comes within 40 steps (a counterexample from reset for the
  // broken copy) and the three segments (2, 2 and 1 bits) have a narrower top one.
  parameter integer Width    = 5,  // counter width
  parameter integer SegWidth = 2   // segment width
) (
  input  wire clk_i,  // clock
  input  wire clr_i,  // synchronous clear (reset or CLEAR)
  input  wire inc_i,  // count
  output wire ok_o    // 1 while the counter behaves as stated above
);

  localparam integer NumSeg  = (Width + SegWidth - 1) / SegWidth;
  localparam integer Latency = NumSeg + 2;  // cycles from inc_i to count_o

  wire [Width-1:0] count;
  topo_veto_board_counter #(.Width(Width), .SegWidth(SegWidth)) u_counter (
    .clk_i (clk_i), .clr_i (clr_i), .inc_i (inc_i), .count_o (count)
  );

  reg [Width-1:0]   prev_q;    // count one step earlier
  reg               zeroed_q;  // the previous step cleared the counter
  reg [Latency-1:0] inc_q;     // inc_i of the last Latency steps (bit 0 the newest), dropped by
                               // a clear
  always @(posedge clk_i) begin
    prev_q   <= count;
    zeroed_q <= clr_i;
    inc_q    <= clr_i ? {Latency{1'b0}} : {inc_q[Latency-2:0], inc_i};
  end

  wire at_max = (prev_q == {Width{1'b1}});
  wire inc_due = inc_q[Latency-1];  // the event that reaches count_o in this step
  assign ok_o = zeroed_q ? (count == {Width{1'b0}}) :
                at_max   ? (count == prev_q) :
                inc_due  ? (count == prev_q + 1'b1) :
                           (count == prev_q);

endmodule
