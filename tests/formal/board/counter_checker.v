// Checker for the proof that the board's counters saturate: from one step to the next a
// counter either stays, or grows by exactly one, or (clear) returns to zero; at all ones it
// stays at all ones until cleared. So a count never wraps silently.

module counter_checker #(
  parameter int Width = 4  // counter width (the logic is the same for every width; 4 keeps a
                           // wrap within 16 steps, so the broken copy fails fast)
) (
  input  wire clk_i,  // clock
  input  wire rst_i,  // synchronous reset of the counter
  input  wire clr_i,  // clear
  input  wire inc_i,  // count
  output wire ok_o    // 1 while the counter behaves as stated above
);

  wire [Width-1:0] count;
  topo_veto_board_counter #(.Width(Width)) u_counter (
    .clk_i (clk_i), .rst_i (rst_i), .clr_i (clr_i), .inc_i (inc_i), .count_o (count)
  );

  reg [Width-1:0] prev_q;    // count one step earlier
  reg             zeroed_q;  // the previous step reset or cleared the counter
  reg             inc_q;     // the previous step counted
  always @(posedge clk_i) begin
    prev_q   <= count;
    zeroed_q <= rst_i | clr_i;
    inc_q    <= inc_i;
  end

  wire at_max = (prev_q == {Width{1'b1}});
  assign ok_o = zeroed_q ? (count == {Width{1'b0}}) :
                at_max   ? (count == prev_q) :
                inc_q    ? (count == prev_q + 1'b1) :
                           (count == prev_q);

endmodule
