# Time per step of sphFlow -parallel for N particles in 3D on P processes (doc/parallel.md, "A model").
# The water a cube of N particles at spacing dx, cut by recursive coordinate bisection (the longest side
# at the share floor(P/2)/P); a box's halo: the other boxes' particles within W dx of it. t_p: CPU
# seconds per particle-step (4 right-hand sides), measured serially at 1e5 particles in 3D. A halo
# refresh sends its values to up to 26 neighbours: latency a per message, bandwidth b.
#   now:     W = 14 dx (3 supports of 2h and the skin h, h = 2 dx), halo particles evaluated as well,
#            4 refreshes a step of 7 doubles (x, u, rho);
#   planned: W = 5 dx (a support and the skin 0.5 h, doc/parallel.md's plan), halo only read,
#            8 refreshes a step (state before the state pass, the gradient pass's results before the
#            force pass) of 8 doubles on average.
import sys
tp = float(sys.argv[1]) if len(sys.argv) > 1 else 70e-6
N, a, b = 1e7, 2e-6, 10e9
L = N ** (1 / 3)

def boxes(lo, hi, P):
    if P == 1:
        return [(lo, hi)]
    axis = max(range(3), key=lambda k: hi[k] - lo[k])
    cut = lo[axis] + (hi[axis] - lo[axis]) * (P // 2) / P
    h1, l2 = list(hi), list(lo)
    h1[axis] = cut
    l2[axis] = cut
    return boxes(lo, h1, P // 2) + boxes(l2, hi, P - P // 2)

def halo(box, W):
    lo, hi = box
    grown, own = 1.0, 1.0
    for k in range(3):
        grown *= min(hi[k] + W, L) - max(lo[k] - W, 0)
        own *= hi[k] - lo[k]
    return grown - own, own

print("| P | owned n | now: halo (largest) | halo fraction | s/step | speed-up | planned: halo (largest) | halo fraction | s/step | speed-up |")
print("|---|---|---|---|---|---|---|---|---|---|")
serial = tp * N
for P in [1, 2, 4, 8, 16, 32, 64, 128, 256]:
    bs = boxes([0, 0, 0], [L, L, L], P)
    row = [str(P), "%.3g" % (N / P)]
    for W, evaluated, refreshes, doubles in [(14, True, 4, 7), (5, False, 8, 8)]:
        hs = [halo(x, W) for x in bs]
        worst = max(hs, key=lambda h: h[1] + (h[0] if evaluated else 0))
        fraction = sum(h[0] for h in hs) / N
        comm = 0 if P == 1 else refreshes * (min(P - 1, 26) * a + 8 * doubles * worst[0] / b)
        t = tp * (worst[1] + (worst[0] if evaluated else 0)) + comm
        row += ["%.3g" % worst[0], "%.2f" % fraction, "%.3g" % t, "%.3g" % (serial / t)]
    print("| " + " | ".join(row) + " |")
