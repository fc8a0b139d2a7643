// A span insertion unit: the span databases of every N-th line, in block RAM.
//
// The rasteriser sends unit u of N the lines y with y mod N = u; a unit stores line y as
// its local line y / N. Each line has two slots of C::db_entries
// entries; an insertion streams the line's active slot through resolve() (one piece a cycle,
// adjacent pieces of one triangle merged) into the other slot, then flips the slot. If the
// result does not fit, the slot is not flipped: the span is dropped and counted (the
// documented overflow policy). Clearing marks every line fresh in one cycle: a fresh line
// reads as the single background entry. A readout streams a line's entries in x order.
#pragma once

#include <string>

#include "raster/span_db.hpp"

namespace tailor::raster {

using namespace hls::literals;

template <class C, class D>
struct db_output {
  db_entry<C, D> entry;
  hls::uint<1, D> last;  // the line's last entry
  HLS_FIELDS(entry, last)
};

// A span database entry as the host sends it in mode 1 (four words).
template <class C, class D>
struct loaded_entry {
  db_entry<C, D> entry;
  line_y<C, D> y;
  hls::uint<C::x_bits, D> index;  // position in the line
  hls::uint<1, D> last;           // the line's last entry
  HLS_FIELDS(entry, y, index, last)
};

template <class C, class D>
struct span_inserter : hls::block<D> {
  using bit = hls::uint<1, D>;
  static constexpr int units = C::insert_units;
  static_assert((units & (units - 1)) == 0 && C::height % units == 0, "insert_units: a power of two dividing the height");
  static constexpr int lines = C::height / units;
  static constexpr int unit_bits = hls::clog2(units);
  static constexpr int line_bits = std::max(1, hls::clog2(lines));
  static constexpr int K = C::db_entries;
  static constexpr int index_bits = hls::clog2(K + 1);
  static constexpr int depth = lines * 2 * K;
  using index = hls::uint<index_bits, D>;
  using local_line = hls::uint<line_bits, D>;

  HLS_STATES(phase, waiting, scan, flush, readout);

  hls::stream_in<span<C, D>> spans{this, "span"};
  hls::in<bit> clear{this, "clear"};
  hls::stream_in<local_line> request{this, "readout"};
  hls::stream_in<loaded_entry<C, D>> load{this, "load"};  // mode 1: entries computed by the host
  hls::stream_out<db_output<C, D>> entries{this, "entry"};
  hls::out<bit> idle{this, "idle"};
  hls::out<bit> dropped{this, "dropped"};  // a span was dropped this cycle
  hls::out<index> peak{this, "peak"};      // most entries any line has held since the clear

  hls::ram<db_entry<C, D>, depth> db{this, "db", hls::memory_kind::block_ram, hls::read_during_write::undefined};
  hls::reg<std::array<index, lines>> count{this, "count"};
  hls::reg<std::array<bit, lines>> active{this, "active"};
  hls::reg<std::array<bit, lines>> fresh{this, "fresh"};
  hls::reg<hls::uint<2, D>> state{this, "state", phase::waiting};
  hls::reg<db_entry<C, D>> incoming{this, "incoming"};
  hls::reg<local_line> line{this, "line"};
  hls::reg<index> position{this, "position"};   // entry being resolved, or next to read out
  hls::reg<hls::uint<2, D>> cursor{this, "cursor"};  // first piece of the entry not yet appended
  hls::reg<hls::uint<index_bits + 1, D>> written{this, "written"};
  hls::reg<db_entry<C, D>> last{this, "last"};
  hls::reg<bit> has_last{this, "has_last", 0_c};
  hls::reg<bit> overflow{this, "overflow", 0_c};
  hls::reg<bit> pending{this, "pending", 0_c};       // readout: a read is out, its entry is due
  hls::reg<bit> pending_last{this, "pending_last", 0_c};
  hls::reg<index> most{this, "most", 1_c};

  std::string module_name() const override { return std::string("span_inserter_") + C::name; }
  std::string source_header() const override { return "raster/insert_unit.hpp"; }
  std::string purpose() const override {
    return "span databases of " + std::to_string(lines) + " lines (every " + std::to_string(units) +
           "th), insertion and readout";
  }
  std::string timing() const override {
    return "an insertion takes one cycle per entry of the line plus one per extra piece, plus two";
  }

  auto address(const local_line& l, const bit& slot, const index& i) const {
    const auto base = (hls::uint<line_bits + 1, D>(l) << 1) | slot;
    return hls::wrap<hls::uint<hls::clog2(depth)>>(hls::uint<hls::clog2(depth) + 8, D>(base) * hls::constant<K>{} + i);
  }

 protected:
  void behaviour() override {
    const auto& counts = static_cast<const std::array<index, lines>&>(count);
    const auto& actives = static_cast<const std::array<bit, lines>&>(active);
    const auto& freshes = static_cast<const std::array<bit, lines>&>(fresh);
    const bit line_active = hls::name(hls::element(actives, line), "line_active");
    const bit line_fresh = hls::name(hls::element(freshes, line), "line_fresh");
    // A fresh line holds the background alone, whatever its count says.
    const index line_count = hls::name(hls::select(line_fresh, 1_c, hls::element(counts, line)), "line_count");
    const bit is_idle = state == phase::waiting;

    spans.ready = is_idle & !clear & !request.valid & !load.valid;
    request.ready = is_idle & !clear & !load.valid;
    load.ready = is_idle & !clear;
    idle = is_idle & !spans.valid & !request.valid & !load.valid;
    dropped = 0_c;
    peak = most;

    // The entry under consideration: the background on a fresh line, else the RAM's data.
    db_entry<C, D> current = db.q();
    hls::when(line_fresh, [&] { current = background_entry<C, D>(); });

    hls::when(clear, [&] {
      std::array<bit, lines> all;
      for (auto& b : all) b = 1_c;
      fresh.next = all;
      most.next = 1_c;
    });

    // Accept a span: read the first entry of its line.
    hls::when(spans.fire(), [&] {
      const auto l = hls::name(hls::wrap<local_line>(spans.data.y >> unit_bits), "span_line");
      incoming.next = entry_of<C>(spans.data);
      line.next = l;
      position.next = 0_c;
      cursor.next = 0_c;
      written.next = 0_c;
      has_last.next = 0_c;
      overflow.next = 0_c;
      state.next = phase::scan;
      db.read(address(l, hls::element(actives, l), index(0_c)));
    });

    // Resolve one piece a cycle, appending to the other slot.
    const auto r = hls::name(resolve<C>(current, static_cast<const db_entry<C, D>&>(incoming)), "resolved");
    hls::when(state == phase::scan, [&] {
      // The first used piece at or after the cursor, and whether another follows it.
      hls::uint<2, D> chosen = 3_c;
      bit found = 0_c;
      for (int p = 3; p >= 0; --p) {
        hls::when(r.used[p] & (cursor <= hls::uint<2, D>(p)), [&] {
          chosen = hls::uint<2, D>(p);
          found = 1_c;
        });
      }
      bit more = 0_c;
      for (int p = 1; p < 4; ++p) hls::when(r.used[p] & (chosen < hls::uint<2, D>(p)), [&] { more = 1_c; });
      db_entry<C, D> piece = r.piece[0];
      for (int p = 1; p < 4; ++p) hls::when(chosen == hls::uint<2, D>(p), [&] { piece = r.piece[p]; });
      hls::name(chosen, "chosen");
      hls::name(more, "more");
      hls::name(piece, "piece");
      (void)found;
      const auto& previous = static_cast<const db_entry<C, D>&>(last);
      hls::when(has_last & continues<C>(previous, piece), [&] {
        db_entry<C, D> merged = previous;
        merged.x1 = piece.x1;
        last.next = merged;
      }).otherwise([&] {
        hls::when(has_last, [&] {
          hls::when(written < hls::constant<K>{}, [&] {
            db.write(address(line, !line_active, hls::wrap<index>(written)), previous);
          }).otherwise([&] { overflow.next = 1_c; });
          written.next = hls::wrap<hls::uint<index_bits + 1>>(written + 1_c);
        });
        last.next = piece;
        has_last.next = 1_c;
      });
      hls::when(more, [&] { cursor.next = hls::wrap<hls::uint<2>>(chosen + 1_c); }).otherwise([&] {
        cursor.next = 0_c;
        const auto following = hls::name(hls::wrap<index>(position + 1_c), "following");
        hls::when(following < line_count, [&] {
          position.next = following;
          db.read(address(line, line_active, following));
        }).otherwise([&] { state.next = phase::flush; });
      });
    });

    // Write the last piece, then take the new slot if everything fitted.
    hls::when(state == phase::flush, [&] {
      const bit fits = hls::name((written < hls::constant<K>{}) & !overflow, "fits");
      hls::when(fits, [&] {
        db.write(address(line, !line_active, hls::wrap<index>(written)), static_cast<const db_entry<C, D>&>(last));
        const auto total = hls::name(hls::wrap<index>(written + 1_c), "total");
        auto c = counts;
        auto a = actives;
        auto f = freshes;
        for (int k = 0; k < lines; ++k) {
          hls::when(line == hls::uint<line_bits, D>(k), [&] {
            c[k] = total;
            a[k] = !line_active;
            f[k] = 0_c;
          });
        }
        count.next = c;
        active.next = a;
        fresh.next = f;
        hls::when(total > most, [&] { most.next = total; });
      }).otherwise([&] { dropped = 1_c; });
      state.next = phase::waiting;
    });

    // Load (mode 1): the host's entries go into slot 0 of their line, in order.
    hls::when(load.fire(), [&] {
      const auto l = hls::name(hls::wrap<local_line>(load.data.y >> unit_bits), "load_line");
      const auto i = hls::wrap<index>(load.data.index);
      db.write(address(l, 0_c, i), load.data.entry);
      hls::when(load.data.last, [&] {
        auto c = counts;
        auto a = actives;
        auto f = freshes;
        const auto total = hls::wrap<index>(i + 1_c);
        for (int k = 0; k < lines; ++k) {
          hls::when(l == hls::uint<line_bits, D>(k), [&] {
            c[k] = total;
            a[k] = 0_c;
            f[k] = 0_c;
          });
        }
        count.next = c;
        active.next = a;
        fresh.next = f;
        hls::when(total > most, [&] { most.next = total; });
      });
    });

    // Readout: one entry a cycle, held while the consumer stalls.
    hls::when(request.fire(), [&] {
      line.next = request.data;
      position.next = 0_c;
      pending.next = 0_c;
      state.next = phase::readout;
    });
    entries.valid = pending;
    entries.data.entry = current;
    entries.data.last = pending_last;
    hls::when(state == phase::readout, [&] {
      const bit consumed = hls::name(pending & entries.ready, "consumed");
      const bit more_to_read = hls::name(position < line_count, "more_to_read");
      const bit can_read = hls::name((!pending | consumed) & more_to_read, "can_read");
      hls::when(can_read, [&] {
        db.read(address(line, line_active, position));
        position.next = hls::wrap<index>(position + 1_c);
        pending_last.next = (position + 1_c) == line_count;
      });
      pending.next = can_read | (pending & !consumed);
      hls::when(!more_to_read & (!pending | consumed), [&] { state.next = phase::waiting; });
    });
  }
};

}  // namespace tailor::raster
