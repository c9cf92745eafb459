"""Work shared among a thread pool's threads: the largest items first, the results in the items' order.

>>> from concurrent.futures import ThreadPoolExecutor
>>> with ThreadPoolExecutor(2) as pool:
...     largest_first(pool, lambda x: x * x, [1, 2, 3], [1, 3, 2])
[1, 4, 9]
>>> largest_first(None, lambda x: -x, [1, 2], [0, 0])
[-1, -2]
"""


def largest_first(pool, work, items, sizes):
    """``[work(item) for item in items]``, in ``pool``'s threads if given (``None``: in this one), the items
    with the largest ``sizes`` started first, so that the last thread to finish has a small one left."""
    if pool is None:
        return [work(item) for item in items]
    order = sorted(range(len(items)), key=lambda k: -sizes[k])
    done = dict(zip(order, pool.map(work, [items[k] for k in order])))
    return [done[k] for k in range(len(items))]
