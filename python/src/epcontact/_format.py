"""Short, exact number formatting for __repr__ (2.1e+11 rather than 210000000000.0, and still round-trips)."""


def number(value: float) -> str:
    value = float(value)
    for digits in range(1, 18):
        text = f"{value:.{digits}g}"
        if float(text) == value:
            return text
    return repr(value)  # NaN and friends
