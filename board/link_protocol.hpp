// The host link's bytes (docs/board.md): command codes and sizes, shared by the board core
// that decodes them and the host code that encodes them, so the two cannot drift.
#pragma once

namespace tailor::board::link_command {

inline constexpr int write = 'W';    // addr16 count16, then count words (16 bits, little-endian): below 0x4000 into the upload buffer, from 0x4000 into the command buffer
inline constexpr int fill = 'F';     // the serial fill: command buffer -> upload buffer (the lines its spans cover); reply 'D'
inline constexpr int process = 'P';  // seed32 frame16 mode8: upload buffer -> back buffer; reply 'D'
inline constexpr int swap = 'S';    // show the back buffer from the next vertical blank; reply 'K'
inline constexpr int read = 'R';    // addr16 count16; reply count pixels of the front buffer
inline constexpr int status = 'Q';  // reply 8 bytes: frames shown, bad commands, dropped, framing errors
inline constexpr int swapped = 'K';
inline constexpr int processed = 'D';
inline constexpr int mode_copy = 0;    // 'P' modes: the frame as it is,
inline constexpr int mode_sensor = 1;  // or through the sensor stage (blur, noise, 14 bits)
inline constexpr int status_bytes = 8;
inline constexpr int sensor_cycles_per_pixel = 11;  // 'P': nine neighbour reads, the last read's data, the pipeline entry
inline constexpr int frame_pixels = 128 * 128;  // addresses 0..16383: y * 128 + x
inline constexpr int command_buffer = 0x4000;   // 'W' addresses of the command buffer's word 0
inline constexpr int command_words = 1 << 14;

// Bytes on the line: a write's header, a process command, a swap; a whole frame shown.
inline constexpr int write_header_bytes = 5;  // 'W' address16 count16
inline constexpr int process_bytes = 8;       // 'P' seed32 frame16 mode8
inline constexpr int swap_bytes = 1;
inline constexpr int frame_bytes = write_header_bytes + 2 * frame_pixels + process_bytes + swap_bytes;

// The shipped iCEBreaker build: the pixel clock is the board's clock, and the line runs at
// 25.125 MHz / 25 = 1.005 Mbaud (the FTDI's 1 Mbaud, 0.5% off).
inline constexpr double board_clock_hz = 25.125e6;
inline constexpr int shipped_cycles_per_bit = 25;
inline constexpr double shipped_baud = board_clock_hz / shipped_cycles_per_bit;

}  // namespace tailor::board::link_command
