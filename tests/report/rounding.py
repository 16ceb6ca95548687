"""Generated text compared with what the code writes now: words exactly, numbers to within one
unit of their last printed digit (the last digit may differ by rounding between machines)."""
import re

NUMBER = re.compile(r"[-+]?\d+(?:\.\d+)?(?:e[-+]?\d+)?")


def last_digit(token: str) -> float:
    """One unit of the last printed digit of a number token (mantissa's decimals, exponent)."""
    mantissa, _, exponent = token.lower().partition("e")
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    return 10.0 ** (int(exponent or 0) - decimals)


def same_up_to_rounding(committed: str, written: str) -> bool:
    """The texts agree word for word, and number for number to within one unit of the last
    printed digit."""
    a, b = NUMBER.split(committed), NUMBER.split(written)
    if a != b:
        return False
    for x, y in zip(NUMBER.findall(committed), NUMBER.findall(written)):
        if abs(float(x) - float(y)) > max(last_digit(x), last_digit(y)) * (1 + 1e-9):
            return False
    return True
