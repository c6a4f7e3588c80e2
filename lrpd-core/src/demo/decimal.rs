//! Exact parsing of plain decimals (`-?[0-9]+(\.[0-9]+)?`) for the
//! streaming readers: the same `f64`, bit for bit, as `str::parse::<f64>`
//! (the nearest double, ties to even), in one pass over the bytes and
//! without the general parser's validation and dispatch.
//!
//! A decimal of at most 19 significant digits and at most 22 fraction
//! digits is `m / 10^e` with `m < 10^19` and `e <= 22`. When `m <= 2^53`
//! both are exact doubles and one correctly rounded division gives the
//! answer (Clinger's fast path). Otherwise `10^e = 5^e · 2^e` with
//! `5^e < 2^52`, and the quotient `m · 2^s / 5^e` is divided out in 128-bit
//! integers with enough bits to round exactly. Anything else (more digits,
//! exponents, a leading `+` or `.`, ...) is left to `str::parse` by the
//! caller: [`plain`] returns `None`.

/// `10^e` as a double, exact for `e <= 22`.
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// The largest integer every smaller one of which is an exact double.
const EXACT_INT: u64 = 1 << 53;

/// The nearest double to `m / 10^e` (ties to even), for `e <= 22`; `None`
/// when `m` exceeds 2^53 and `e` is 0 (an integer the caller hands to
/// `str::parse`).
#[inline]
pub(super) fn ratio(m: u64, e: usize) -> Option<f64> {
    if m <= EXACT_INT {
        // Both operands exact: one IEEE division rounds correctly.
        return Some(m as f64 / *POW10.get(e)?);
    }
    if e == 0 || e > 22 {
        return None;
    }
    let five = 5u64.pow(e as u32);
    let five_bits = 64 - five.leading_zeros() as i32;
    let m_bits = 64 - m.leading_zeros() as i32;
    // m·2^s lies in [2^(54 + five_bits), 2^(55 + five_bits)), so the
    // quotient q by 5^e (in (2^(five_bits - 1), 2^five_bits]) lies in
    // [2^54, 2^56): at least two bits below the 53 kept.
    let s = 54 + five_bits - m_bits + 1;
    if !(0..=64).contains(&s) {
        return None;
    }
    let scaled = u128::from(m) << s;
    let q = scaled / u128::from(five);
    let exact = scaled.is_multiple_of(u128::from(five));
    let q = u64::try_from(q).ok()?;
    let q_bits = 64 - q.leading_zeros() as i32;
    let drop = q_bits - 53;
    if !(1..=8).contains(&drop) {
        return None;
    }
    let mut mantissa = q >> drop;
    let rest = q & ((1u64 << drop) - 1);
    let half = 1u64 << (drop - 1);
    let up = rest > half || (rest == half && (!exact || mantissa & 1 == 1));
    let mut shift = drop - s - e as i32;
    if up {
        mantissa += 1;
        if mantissa == EXACT_INT {
            mantissa >>= 1;
            shift += 1;
        }
    }
    // mantissa · 2^shift, a normal double: the product by a power of two
    // is exact.
    if !(-1000..=1000).contains(&shift) {
        return None;
    }
    let scale = f64::from_bits(((1023 + shift) as u64) << 52);
    Some(mantissa as f64 * scale)
}

/// A plain decimal at the start of `bytes`, ended by `,`, `\n` or the end
/// of `bytes`: its value and length, `Some((NaN, 0))` for an empty field.
/// `None` when the field is anything else or has more than 19 significant
/// or 22 fraction digits: the caller then asks `str::parse`.
#[inline]
pub(super) fn plain(bytes: &[u8]) -> Option<(f64, usize)> {
    let mut i = 0;
    let negative = bytes.first() == Some(&b'-');
    if negative {
        i = 1;
    } else if matches!(bytes.first(), None | Some(b',' | b'\n')) {
        return Some((f64::NAN, 0));
    }
    let mut m = 0u64;
    let mut significant = 0usize;
    let int_start = i;
    while let Some(&b) = bytes.get(i) {
        let digit = b.wrapping_sub(b'0');
        if digit > 9 {
            break;
        }
        significant += usize::from(m != 0 || digit != 0);
        m = m.wrapping_mul(10).wrapping_add(u64::from(digit));
        i += 1;
    }
    if i == int_start {
        return None;
    }
    let mut fraction = 0;
    if bytes.get(i) == Some(&b'.') {
        i += 1;
        let frac_start = i;
        if m == 0 {
            // Zeros before the first significant digit only scale.
            while bytes.get(i) == Some(&b'0') {
                i += 1;
            }
        }
        // From here every digit is significant: eight at a time.
        while let Some(v) = bytes.get(i..i + 8).and_then(eight_digits) {
            m = m.wrapping_mul(100_000_000).wrapping_add(v);
            significant += 8;
            i += 8;
        }
        while let Some(&b) = bytes.get(i) {
            let digit = b.wrapping_sub(b'0');
            if digit > 9 {
                break;
            }
            significant += 1;
            m = m.wrapping_mul(10).wrapping_add(u64::from(digit));
            i += 1;
        }
        fraction = i - frac_start;
        if fraction == 0 {
            return None;
        }
    }
    if significant > 19 || fraction > 22 || !matches!(bytes.get(i), None | Some(b',' | b'\n')) {
        return None;
    }
    let v = ratio(m, fraction)?;
    Some((if negative { -v } else { v }, i))
}

/// The value of eight ASCII digits (`bytes` holds exactly eight), or
/// `None` if one of them is not a digit: all eight at once in a 64-bit
/// word (the first digit in the lowest byte).
#[inline]
fn eight_digits(bytes: &[u8]) -> Option<u64> {
    let word = u64::from_le_bytes(bytes.try_into().ok()?);
    // Every byte in 0x30..=0x39: its high nibble is 3, and adding 6 does
    // not carry into it.
    let high = word & 0xF0F0_F0F0_F0F0_F0F0;
    let carried = word.wrapping_add(0x0606_0606_0606_0606) & 0xF0F0_F0F0_F0F0_F0F0;
    if high | (carried >> 4) != 0x3333_3333_3333_3333 {
        return None;
    }
    let v = word - 0x3030_3030_3030_3030;
    // Pairs, then quadruples, then the eight digits (most significant
    // first in the text, so in the lowest byte).
    let v = v.wrapping_mul(10).wrapping_add(v >> 8);
    let v = ((v & 0x0000_00FF_0000_00FF).wrapping_mul(100 + (1_000_000 << 32)))
        .wrapping_add(((v >> 16) & 0x0000_00FF_0000_00FF).wrapping_mul(1 + (10_000 << 32)))
        >> 32;
    Some(v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// `plain` agrees with `str::parse` whenever it answers.
    fn agrees(text: &str) -> Result<(), TestCaseError> {
        if let Some((v, len)) = plain(text.as_bytes()) {
            prop_assert_eq!(len, text.len());
            let want: f64 = text.parse().expect("a plain decimal parses");
            prop_assert_eq!(v.to_bits(), want.to_bits(), "{}", text);
        }
        Ok(())
    }

    #[test]
    fn eight_digits_at_once() {
        assert_eq!(eight_digits(b"12345678"), Some(12_345_678));
        assert_eq!(eight_digits(b"00000009"), Some(9));
        assert_eq!(eight_digits(b"99999999"), Some(99_999_999));
        let bad: [&[u8]; 6] = [
            b"1234567/",
            b"1234567:",
            b"-1234567",
            b"1234 678",
            b"1234\xff678",
            b"123\x00\x005678",
        ];
        for bad in bad {
            assert_eq!(eight_digits(bad), None, "{bad:?}");
        }
    }

    #[test]
    fn known_values() {
        for text in [
            "0",
            "-0",
            "4.7",
            "0.01",
            "4.708881529718909",
            "-0.0036220061028924277",
            "9007199254740993",
            "9007199254740993.5",
            "0.9999999999999999999",
            "1.7976931348623157",
            "123456789.0123456789",
            "0.0000000000000000000001",
        ] {
            agrees(text).unwrap();
        }
        assert!(plain(b"-0").unwrap().0.is_sign_negative());
        assert_eq!(plain(b",").map(|(v, n)| (v.is_nan(), n)), Some((true, 0)));
        for refused in [
            "+1",
            ".5",
            "1.",
            "1e5",
            "1 ",
            "inf",
            "-",
            "00000000000000000001.12345678901234567890",
        ] {
            let whole = plain(refused.as_bytes()).filter(|&(_, n)| n == refused.len());
            assert!(whole.is_none(), "{refused}");
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]

        /// Every double as the writer prints it (shortest round trip).
        #[test]
        fn shortest_round_trip_of_any_double(bits in any::<u64>()) {
            let v = f64::from_bits(bits);
            prop_assume!(v.is_finite());
            let text = format!("{v:?}");
            agrees(&text)?;
            if let Some((parsed, _)) = plain(text.as_bytes()) {
                prop_assert_eq!(parsed.to_bits(), v.to_bits());
            }
        }

        /// Doubles of the size of positions and angles, printed with up to
        /// 22 decimals (so that digits go past the round-trip ones).
        #[test]
        fn fixed_decimals(v in -1000.0f64..1000.0, decimals in 0usize..23) {
            agrees(&format!("{v:.decimals$}"))?;
        }

        /// Arbitrary digit strings: ties, long runs of nines and zeros.
        #[test]
        fn digit_strings(
            negative in any::<bool>(),
            int in "[0-9]{1,20}",
            frac in proptest::option::of("[0-9]{1,23}"),
        ) {
            let mut text = String::new();
            if negative {
                text.push('-');
            }
            text.push_str(&int);
            if let Some(f) = frac {
                text.push('.');
                text.push_str(&f);
            }
            agrees(&text)?;
        }

        /// Halfway cases: a 54-bit odd mantissa, exactly between two
        /// doubles, written out in full.
        #[test]
        fn exact_halfway_points(m in (1u64 << 53)..(1u64 << 54), e in 1u32..20) {
            let m = m | 1;
            // m / 2^e has e fraction digits in decimal.
            let whole = m >> e;
            let frac = m & ((1u64 << e) - 1);
            let digits = (u128::from(frac) * 10u128.pow(e)) >> e;
            let text = format!("{whole}.{digits:0width$}", width = e as usize);
            agrees(&text)?;
        }
    }
}
