// The same multiply with its operands and product in registers without reset: Yosys packs
// them into the SB_MAC16, which is then clocked by clk and timed. check-routed passes it.
module registered_dsp (
  input  wire clk,
  input  wire din,
  output wire dout
);
  reg [31:0] shift;
  reg [15:0] a, b;
  reg [31:0] product;
  always @(posedge clk) shift <= {shift[30:0], din};
  always @(posedge clk) begin
    a <= shift[15:0];
    b <= shift[31:16];
    product <= a * b;
  end
  assign dout = ^product;
endmodule
