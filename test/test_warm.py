"""deploy_planner.warm and _kernel_cache: one process compiles, the others wait; a default cache."""
import os
import subprocess
import sys
import textwrap

from deploy_planner import _kernel_cache
from deploy_planner.warm import compile_lock

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def test_default_cache_dir_is_the_checkout_cache():
    assert _kernel_cache.default_cache_dir() == _kernel_cache.CHECKOUT / ".numba_cache"


def test_unset_numba_cache_dir_gets_the_default_before_numba_loads():
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
    out = subprocess.run([sys.executable, "-c", "import deploy_planner.astro.kepler, numba.core.config as c; "
                          "print(c.CACHE_DIR)"], env=env, cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == str(_kernel_cache.default_cache_dir())


def test_an_explicit_numba_cache_dir_wins(tmp_path):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path))
    out = subprocess.run([sys.executable, "-c", "import deploy_planner, os; print(os.environ['NUMBA_CACHE_DIR'])"],
                         env=env, cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert out.stdout.strip() == str(tmp_path)


def test_a_second_process_waits_for_the_compile_lock(tmp_path):
    """The waiter says so and gets the lock only after the holder let go (a handshake, no sleeps)."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path))
    holder = textwrap.dedent("""
        import sys
        from deploy_planner.warm import compile_lock
        with compile_lock():
            print("held", flush=True)
            sys.stdin.readline()
            print("released", flush=True)
    """)
    waiter = textwrap.dedent("""
        from deploy_planner.warm import compile_lock
        with compile_lock(lambda text: print(text, flush=True)):
            print("got it", flush=True)
    """)
    a = subprocess.Popen([sys.executable, "-c", holder], env=env, cwd=ROOT, stdin=subprocess.PIPE,
                         stdout=subprocess.PIPE, text=True)
    assert a.stdout.readline().strip() == "held"
    b = subprocess.Popen([sys.executable, "-c", waiter], env=env, cwd=ROOT, stdout=subprocess.PIPE, text=True)
    assert b.stdout.readline().strip() == "waiting for another process that is compiling or loading the kernels"
    a.stdin.write("go\n")
    a.stdin.flush()
    assert a.stdout.readline().strip() == "released"
    assert b.stdout.readline().strip() == "got it"
    assert a.wait(timeout=60) == 0 and b.wait(timeout=60) == 0


def test_a_hung_holder_does_not_block_forever(tmp_path):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path), DEPLOY_PLANNER_LOCK_WAIT_S="0.5")
    holder = subprocess.Popen([sys.executable, "-c", "import sys; from deploy_planner.warm import compile_lock\n"
                               "with compile_lock():\n    print('held', flush=True); sys.stdin.readline()"],
                              env=env, cwd=ROOT, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        out = subprocess.run([sys.executable, "-c", "from deploy_planner.warm import compile_lock\n"
                              "with compile_lock(print):\n    print('went on')"],
                             env=env, cwd=ROOT, capture_output=True, text=True, timeout=60)
        assert out.stdout.splitlines()[-2:] == ["the kernel lock was not released within 0.5 s; going on without it",
                                                "went on"]
    finally:
        holder.kill()
        holder.wait()


def test_the_lock_is_free_when_nobody_holds_it(tmp_path, monkeypatch):
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path))
    told = []
    with compile_lock(told.append) as waited:
        pass
    assert not told and waited >= 0.0
