using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>
/// The refractive index of any <see cref="IFieldTable"/> as an <see cref="IIndexJumpField"/> for the GRIN transport,
/// by <see cref="FieldEvaluation"/> and <see cref="FieldJumpEvaluation"/> (every field's box tested, in field order: the
/// same sums as <see cref="FieldSystem"/>, which only prunes the candidates first).
/// </summary>
public readonly struct TableField<TTable>(TTable table) : IIndexJumpField where TTable : struct, IFieldTable
{
    public TTable Table => table;

    public double IndexAt(Double3 p, out Double3 gradient) => FieldEvaluation.IndexAt(in table, p, out gradient);

    public bool FirstJumpCrossing(Double3 a, Double3 b, out int surface, out double t) => FieldJumpEvaluation.FirstJumpCrossing(in table, a, b, out surface, out t);

    public double JumpLevel(int surface, Double3 p, out Double3 gradient) => FieldJumpEvaluation.JumpLevel(in table, surface, p, out gradient);
}
